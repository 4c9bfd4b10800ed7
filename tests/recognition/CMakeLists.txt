# Tests of the forced alignment (recognition/align.h) against espeak-ng's phone times.
phonoscope_test(recognition_tests SOURCES align_test.cpp
  LIBS phonoscope_recognition phonoscope_audio)
