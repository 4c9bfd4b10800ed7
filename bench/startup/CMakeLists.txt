# Whole-process times of the commands a user waits for at the start: `phonoscope --help`,
# `analyse` of 60 s of speech, `trace` of a 3 s GRID clip (the program as users run it).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ESPEAK REQUIRED IMPORTED_TARGET espeak-ng)
add_executable(bench_startup bench_startup.cpp ${CMAKE_SOURCE_DIR}/tests/audio/synth_speech.cpp)
target_include_directories(bench_startup PRIVATE ${CMAKE_SOURCE_DIR}/tests/audio)
target_link_libraries(bench_startup PRIVATE phonoscope_audio phonoscope_common PkgConfig::ESPEAK PkgConfig::SNDFILE
  benchmark::benchmark_main)
target_compile_definitions(bench_startup PRIVATE PHONOSCOPE_CLI="$<TARGET_FILE:phonoscope>"
  PHONOSCOPE_SHARED_DIR="${PHONOSCOPE_SHARED_DIR}")
add_dependencies(bench_startup phonoscope)
