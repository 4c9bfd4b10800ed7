# The pipeline as users run it: trace, sync, compare on the GRID clips; run and demo end
# to end (clips checked with ffprobe); the viseme table learned leaving each clip out; clips
# rendered with a variation (blinks at their drawn times, the head moving).
phonoscope_test(pipeline_tests SOURCES pipeline_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(pipeline_tests phonoscope)
phonoscope_test(learn_tests SOURCES learn_test.cpp LIBS phonoscope_pipeline phonoscope_face)
add_dependencies(learn_tests phonoscope_modules)
phonoscope_test(varied_render_tests SOURCES varied_render_test.cpp LIBS phonoscope_pipeline)
