# The fuzz targets of fuzz/ run for a few seconds each by scripts/fuzz.sh, built with Clang
# (ASan, UBSan, libFuzzer) in a build folder of their own, on seeds this build's program
# makes; skipped, saying so, when clang++ is not installed. Its first run builds the
# project a second time with the sanitizers, which takes a while on two cores.
add_test(NAME fuzz_readers COMMAND ${CMAKE_SOURCE_DIR}/scripts/fuzz.sh 3)
set_tests_properties(fuzz_readers PROPERTIES
  ENVIRONMENT "FUZZ_BUILD=${CMAKE_BINARY_DIR}/fuzz-build;PHONOSCOPE=$<TARGET_FILE:phonoscope>"
  SKIP_RETURN_CODE 77 TIMEOUT 5400 RUN_SERIAL TRUE)
