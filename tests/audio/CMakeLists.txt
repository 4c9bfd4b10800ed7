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

