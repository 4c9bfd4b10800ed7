# Tests of the fit of muscle tensions to traced keys (fitting/fit.h, fitting/model_space.h).
find_package(Ceres REQUIRED)
phonoscope_test(fitting_tests
  SOURCES synthetic.cpp roundtrip_test.cpp fromkin_test.cpp model_space_test.cpp bad_input_test.cpp fit_json_test.cpp real_keys_test.cpp fit_behaviour_test.cpp cli_test.cpp
  LIBS phonoscope_fitting phonoscope_face phonoscope_speechmap phonoscope_trace Ceres::ceres)
