# Phonoscope: muscle-driven 3D lip sync from a dialogue sound track.
cmake_minimum_required(VERSION 3.20)
project(phonoscope VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)

# Where tests and benchmarks look for the shared corpora (absent: they skip).
set(PHONOSCOPE_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "Shared data folder")

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# The libraries, bottom up: audio and face, then fitting and speechmap, render, app.
add_subdirectory(audio)
add_subdirectory(face)
add_subdirectory(fitting)
add_subdirectory(speechmap)
add_subdirectory(render)
add_subdirectory(app)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
option(PHONOSCOPE_BENCH "Build the benchmarks" ON)
if(PHONOSCOPE_BENCH)
  add_subdirectory(bench)
endif()
