add_executable(bench_face bench_face.cpp)
target_link_libraries(bench_face PRIVATE phonoscope_face benchmark::benchmark benchmark::benchmark_main)
