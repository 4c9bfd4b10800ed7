# Render tests: the renderer on meshes of known shape and on the default face, clips
# checked with ffprobe, tension tracks, the render command and its bad input.
phonoscope_test(render_tests
  SOURCES render_test.cpp face_render_test.cpp clip_test.cpp cli_test.cpp variation_test.cpp own_look_test.cpp
          gaze_test.cpp
  LIBS phonoscope_render phonoscope_face nlohmann_json::nlohmann_json)
add_dependencies(render_tests phonoscope)

# Whether the rendered face reads to the 68-point landmark model (trace): rendered clips
# traced, their openings and widths against the model's own.
phonoscope_test(face_reading_tests
  SOURCES face_reading_test.cpp
  LIBS phonoscope_render phonoscope_face phonoscope_trace phonoscope_speechmap phonoscope_common)
