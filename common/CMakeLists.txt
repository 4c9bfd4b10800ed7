# common: what every stage shares and nothing stage-specific: outputs written atomically,
# child processes, cleanup on signals, modules, CSV, text, statistics of series, frame
# counting. Uses: the C++ standard library and POSIX only.
phonoscope_library(common)
target_link_libraries(phonoscope_common PUBLIC Threads::Threads ${CMAKE_DL_LIBS})
set_source_files_properties(module.cpp PROPERTIES
  COMPILE_DEFINITIONS PHONOSCOPE_BUILD_MODULE_DIR="${PHONOSCOPE_MODULE_OUTPUT_DIR}")
