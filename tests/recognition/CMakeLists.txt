# Tests of the forced alignment and recognition (recognition/align.h) on real speech and
# against espeak-ng's phone times (the audio tests' synthesiser).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ESPEAK REQUIRED IMPORTED_TARGET espeak-ng)
phonoscope_test(recognition_tests SOURCES align_test.cpp synthetic_speech_test.cpp ../audio/synth_speech.cpp
  LIBS phonoscope_recognition phonoscope_audio PkgConfig::ESPEAK PkgConfig::SNDFILE)
