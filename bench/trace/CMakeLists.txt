# Tracing speed (trace/trace.h): frames traced per second on the GRID clips.
add_executable(bench_trace trace_bench.cpp)
target_link_libraries(bench_trace PRIVATE phonoscope_trace benchmark::benchmark_main)
target_compile_definitions(bench_trace PRIVATE PHONOSCOPE_SHARED_DIR="${PHONOSCOPE_SHARED_DIR}")
