# Tests of the keys file format and its importers (keys/keys.h).
phonoscope_test(keys_tests
  SOURCES keys_test.cpp importers_test.cpp bad_input_test.cpp
  LIBS phonoscope_keys phonoscope_fitting)
