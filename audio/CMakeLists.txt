# The audio library (SPEC 5): reads a sound track, resamples it and finds the accents,
# pauses and voiced stretches of the exposure sheet. Public header: audio/audio.h.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET GLOBAL sndfile)
pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET GLOBAL fftw3f)
pkg_check_modules(SOXR REQUIRED IMPORTED_TARGET GLOBAL soxr)

file(GLOB _sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(phonoscope_audio STATIC ${_sources})
target_include_directories(phonoscope_audio PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(phonoscope_audio PRIVATE
  PkgConfig::SNDFILE PkgConfig::FFTW3F PkgConfig::SOXR nlohmann_json::nlohmann_json)
