# GoogleTest suites, one folder per library; each test binary registers with CTest.
find_package(GTest REQUIRED)
include(GoogleTest)

# phonoscope_test(NAME SOURCES... LIBS ...): a test binary discovered by CTest.
function(phonoscope_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    PHONOSCOPE_SHARED_DIR="${PHONOSCOPE_SHARED_DIR}"
    PHONOSCOPE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    PHONOSCOPE_CLI="$<TARGET_FILE:phonoscope>")
  add_dependencies(${name} phonoscope_modules)  # the stages load their modules at run time
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

file(GLOB _suites LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(_s ${_suites})
  if(IS_DIRECTORY ${_s} AND EXISTS ${_s}/CMakeLists.txt)
    add_subdirectory(${_s})
  endif()
endforeach()
