# Batch benchmark: clips per minute of a batch of 20 three-second clips from transcripts
# (espeak-ng speech made at start-up), 320x240 at 25 fps, with one job and with two, and
# with two jobs and every row given an identity and a variation.
add_executable(bench_batch bench_batch.cpp)
target_link_libraries(bench_batch PRIVATE benchmark::benchmark_main)
target_compile_definitions(bench_batch PRIVATE PHONOSCOPE_CLI="$<TARGET_FILE:phonoscope>")
add_dependencies(bench_batch phonoscope)
