# audio (SPEC 5): reads a sound track, resamples it and finds the accents, pauses and
# voiced stretches of the exposure sheet. Public header: audio/audio.h; internal:
# audio/detail/. Uses: common, libsndfile, FFTW, libsoxr (the ffmpeg program for the
# sound of video files).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET GLOBAL sndfile)
pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET GLOBAL fftw3f)
pkg_check_modules(SOXR REQUIRED IMPORTED_TARGET GLOBAL soxr)
phonoscope_library(audio)
target_link_libraries(phonoscope_audio PUBLIC phonoscope_common PRIVATE Threads::Threads
  PkgConfig::SNDFILE PkgConfig::FFTW3F PkgConfig::SOXR nlohmann_json::nlohmann_json)
