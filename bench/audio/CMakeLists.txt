# Benchmarks of the audio analysis: real-time factors for 3 s, 60 s and 10 min of speech.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ESPEAK REQUIRED IMPORTED_TARGET espeak-ng)
add_executable(bench_audio bench_audio.cpp ${CMAKE_SOURCE_DIR}/tests/audio/synth_speech.cpp)
target_include_directories(bench_audio PRIVATE ${CMAKE_SOURCE_DIR}/tests/audio)
target_link_libraries(bench_audio PRIVATE phonoscope_audio PkgConfig::ESPEAK PkgConfig::SNDFILE
  benchmark::benchmark_main)
