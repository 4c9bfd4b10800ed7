# Speech map benchmarks: phonetic path (alignment + tracks) real-time factors.
add_executable(bench_speechmap bench_speechmap.cpp)
target_link_libraries(bench_speechmap PRIVATE phonoscope_speechmap phonoscope_recognition phonoscope_audio
  benchmark::benchmark_main)
target_compile_definitions(bench_speechmap PRIVATE PHONOSCOPE_SHARED_DIR="${PHONOSCOPE_SHARED_DIR}")
