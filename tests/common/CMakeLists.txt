# Tests of the shared pieces: frame counting, statistics, CSV, text, child processes,
# atomic outputs and cleanup.
phonoscope_test(common_tests
  SOURCES frames_test.cpp statistics_test.cpp csv_test.cpp text_test.cpp subprocess_test.cpp
    atomic_output_test.cpp
  LIBS phonoscope_common)
