# Tests of the keys file format and its importers (fitting/keys.h).
phonoscope_test(fitting_keys_tests
  SOURCES keys_test.cpp importers_test.cpp bad_input_test.cpp
  LIBS phonoscope_fitting)
