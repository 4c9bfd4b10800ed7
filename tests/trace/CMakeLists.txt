# Tests of tracing mouth keys from video (trace/trace.h) and of `phonoscope trace`; the
# landmark model's loader and cache are the tracker module's internals (its object library).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
phonoscope_test(trace_tests
  SOURCES stabilise_test.cpp select_test.cpp grid_test.cpp bad_video_test.cpp cli_test.cpp landmark_model_test.cpp
  LIBS phonoscope_trace phonoscope_trace_module_objects phonoscope_image phonoscope_fitting ${OpenCV_LIBS})
add_dependencies(trace_tests phonoscope)
