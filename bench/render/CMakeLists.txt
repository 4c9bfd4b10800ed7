# Render benchmarks: frames per second at 640x480 4x MSAA (front view, default face) and
# the wall time of a 10 s clip encoded with sound.
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE phonoscope_render phonoscope_face benchmark::benchmark_main)
