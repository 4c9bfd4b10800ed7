# Google Benchmark suites, one folder per library (phonoscope bench_* executables).
find_package(benchmark REQUIRED)
file(GLOB _suites LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(_s ${_suites})
  if(IS_DIRECTORY ${_s} AND EXISTS ${_s}/CMakeLists.txt)
    add_subdirectory(${_s})
  endif()
endforeach()
