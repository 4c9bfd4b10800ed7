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
add_compile_definitions(PHONOSCOPE_VERSION="${PROJECT_VERSION}")

# Where tests and benchmarks look for the shared corpora (absent: they skip).
set(PHONOSCOPE_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "Shared data folder")

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# Static libraries go into modules (shared objects) too: position-independent code.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(PHONOSCOPE_MODULE_OUTPUT_DIR "${CMAKE_BINARY_DIR}/modules")

# phonoscope_library(NAME): the library of a stage folder, from every .cpp in it; the
# project root is its include root (headers are named "stage/header.h").
function(phonoscope_library name)
  file(GLOB _sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
  add_library(phonoscope_${name} STATIC ${_sources})
  target_include_directories(phonoscope_${name} PUBLIC ${CMAKE_SOURCE_DIR})
endfunction()

# phonoscope_module(NAME LIBS ...): the stage's module (common/module.h), from every .cpp
# in its module/ folder, as modules/phonoscope-NAME.so: self-contained (the static
# libraries it uses linked in, their symbols kept private), exporting only its entry. The
# sources are compiled once, into the OBJECT library phonoscope_NAME_module_objects, which
# tests and benchmarks link to reach the module's internals (its headers are
# "stage/module/header.h").
add_custom_target(phonoscope_modules)
function(phonoscope_module name)
  cmake_parse_arguments(M "" "" "LIBS" ${ARGN})
  file(GLOB _sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/module/*.cpp")
  set(_objects phonoscope_${name}_module_objects)
  add_library(${_objects} OBJECT ${_sources})
  target_include_directories(${_objects} PUBLIC ${CMAKE_SOURCE_DIR})
  target_link_libraries(${_objects} PUBLIC ${M_LIBS})
  set_target_properties(${_objects} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  add_library(phonoscope_${name}_module MODULE $<TARGET_OBJECTS:${_objects}>)
  target_link_libraries(phonoscope_${name}_module PRIVATE ${M_LIBS})
  target_link_options(phonoscope_${name}_module PRIVATE -Wl,--exclude-libs,ALL -Wl,-Bsymbolic -Wl,--no-undefined)
  set_target_properties(phonoscope_${name}_module PROPERTIES PREFIX "" OUTPUT_NAME "phonoscope-${name}"
    LINKER_LANGUAGE CXX LIBRARY_OUTPUT_DIRECTORY "${PHONOSCOPE_MODULE_OUTPUT_DIR}")
  add_dependencies(phonoscope_modules phonoscope_${name}_module)
endfunction()

# The fuzz build (scripts/fuzz.sh makes it in a folder of its own): everything compiled with
# Clang's AddressSanitizer, UndefinedBehaviorSanitizer and libFuzzer's coverage, and the
# fuzz targets of fuzz/, one per reader.
option(PHONOSCOPE_FUZZ "Build the libFuzzer targets (Clang only; see scripts/fuzz.sh)" OFF)
if(PHONOSCOPE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PHONOSCOPE_FUZZ needs Clang (CC=clang CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=all -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# The libraries in the order the data flows through them (SPEC 1; README "Architecture").
add_subdirectory(common)       # files, processes, CSV, text, statistics, frames
add_subdirectory(audio)        # sound track -> accents, pauses, voicing, opening
add_subdirectory(face)         # the face model: muscles, jaw, Bezier lips, head
add_subdirectory(image)        # RGB images, PNG, text, lines
add_subdirectory(keys)         # traced mouth keys: the format and its importers
add_subdirectory(trace)        # video of the actor -> keys (dlib)
add_subdirectory(fitting)      # keys -> muscle tensions (Ceres)
add_subdirectory(speechmap)    # phones, fitted keys or sound -> tension tracks
add_subdirectory(recognition)  # transcript + sound -> phone timings (PocketSphinx)
add_subdirectory(render)       # tracks on the face -> frames, clips (OpenGL, ffmpeg)
add_subdirectory(compare)      # syncs scored against the traced mouth
add_subdirectory(exporters)    # tracks -> Rhubarb, Moho, glTF, tables
add_subdirectory(pipeline)     # the stages as functions, composed
add_subdirectory(batch)        # clips by the hundred from a manifest
add_subdirectory(cli)          # the phonoscope command

if(PHONOSCOPE_FUZZ)
  add_subdirectory(fuzz)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
option(PHONOSCOPE_BENCH "Build the benchmarks" ON)
if(PHONOSCOPE_BENCH)
  add_subdirectory(bench)
endif()
