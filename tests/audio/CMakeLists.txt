# Tests of the audio library: reading, resampling, features, accents on synthetic speech
# (espeak-ng phoneme timings) and real speech, writers, the analyse command, bad input.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ESPEAK REQUIRED IMPORTED_TARGET espeak-ng)
phonoscope_test(audio_tests
  SOURCES synth_speech.cpp accents_test.cpp real_speech_test.cpp read_test.cpp
    resample_test.cpp features_test.cpp writers_test.cpp cli_test.cpp
    corrupt_test.cpp sound_track_test.cpp
  LIBS phonoscope_audio PkgConfig::ESPEAK PkgConfig::SNDFILE nlohmann_json::nlohmann_json)
add_dependencies(audio_tests phonoscope)  # the command-line tests run it

# libFuzzer target for the reader (Clang only; see the comment in fuzz_read.cpp).
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(fuzz_read_audio fuzz_read.cpp)
  target_compile_options(fuzz_read_audio PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_read_audio PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_read_audio PRIVATE phonoscope_audio)
endif()
