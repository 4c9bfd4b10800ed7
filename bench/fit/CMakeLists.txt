# Speed of the fit of muscle tensions to traced keys (SPEC 4): keys per second on one core.
find_package(Ceres REQUIRED)
add_executable(bench_fit bench_fit.cpp ${CMAKE_SOURCE_DIR}/tests/fitting/synthetic.cpp)
target_include_directories(bench_fit PRIVATE ${CMAKE_SOURCE_DIR}/tests/fitting)
target_compile_definitions(bench_fit PRIVATE PHONOSCOPE_SHARED_DIR="${PHONOSCOPE_SHARED_DIR}")
target_link_libraries(bench_fit PRIVATE phonoscope_fitting phonoscope_trace phonoscope_face Ceres::ceres benchmark::benchmark_main)
