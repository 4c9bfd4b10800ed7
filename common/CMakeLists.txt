# common: what every stage shares and nothing stage-specific: outputs written atomically,
# child processes, cleanup on signals, CSV, text, statistics of series, frame counting.
# Uses: the C++ standard library and POSIX only.
phonoscope_library(common)
target_link_libraries(phonoscope_common PUBLIC Threads::Threads)
