# `phonoscope rig` of a 40.6k-vertex head, the whole process (target < 2 s), and the rigging
# alone from given landmarks (face::rigCharacter).
add_executable(bench_rig bench_rig.cpp ${CMAKE_SOURCE_DIR}/tests/character/test_head.cpp)
target_include_directories(bench_rig PRIVATE ${CMAKE_SOURCE_DIR}/tests/character)
target_link_libraries(bench_rig PRIVATE phonoscope_face phonoscope_common benchmark::benchmark_main)
target_compile_definitions(bench_rig PRIVATE PHONOSCOPE_CLI="$<TARGET_FILE:phonoscope>")
add_dependencies(bench_rig phonoscope)
