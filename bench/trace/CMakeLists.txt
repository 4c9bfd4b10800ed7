# Tracing speed (trace/trace.h): frames traced per second on the GRID clips; and the
# landmark model's load (the tracker module's internals, through its object library).
add_executable(bench_trace trace_bench.cpp landmark_load_bench.cpp)
target_link_libraries(bench_trace PRIVATE phonoscope_trace phonoscope_trace_module_objects phonoscope_image
  benchmark::benchmark_main)
target_compile_definitions(bench_trace PRIVATE PHONOSCOPE_SHARED_DIR="${PHONOSCOPE_SHARED_DIR}")
add_dependencies(bench_trace phonoscope_modules)  # the tracer loads its module at run time
