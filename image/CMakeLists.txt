# image: the 8-bit RGB image, PNG files (libpng), text (FreeType, DejaVu Sans), lines,
# dots and resampled regions: what frames, stills, plots and contact sheets are made of.
# Video files decoded to frames (image/video.h, the ffmpeg program). Public headers:
# image/image.h, image/video.h. Uses: common, libpng, FreeType, stb_image (texture files:
# PNG and JPEG in memory), nlohmann-json.
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
phonoscope_library(image)
target_link_libraries(phonoscope_image PUBLIC phonoscope_common PRIVATE PNG::PNG Freetype::Freetype PkgConfig::STB
  nlohmann_json::nlohmann_json)
