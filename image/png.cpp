// PNG files through libpng: 8-bit RGB written at compression level 3 (fast; the same
// pixels always give the same bytes), any PNG read into 8-bit RGB.
#include "image/image.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace phonoscope::image {
namespace {

struct File {
  std::FILE* f;
  ~File() {
    if (f) std::fclose(f);
  }
};

}  // namespace

void writePng(const Image& image, const std::string& path) {
  if (image.width < 1 || image.height < 1 || image.rgb.size() != std::size_t(image.width) * image.height * 3)
    throw std::runtime_error(path + ": empty or inconsistent image");
  File file{std::fopen(path.c_str(), "wb")};
  if (!file.f) throw std::runtime_error(path + ": cannot write PNG");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error(path + ": cannot write PNG");
  }
  png_init_io(png, file.f);
  png_set_compression_level(png, 3);
  png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) png_write_row(png, image.pixel(0, y));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(file.f) != 0) throw std::runtime_error(path + ": cannot write PNG");
}

Image readPng(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error(path + ": image not found");
  File file{std::fopen(path.c_str(), "rb")};
  png_byte signature[8] = {};
  if (!file.f || std::fread(signature, 1, 8, file.f) != 8 || png_sig_cmp(signature, 0, 8) != 0)
    throw std::runtime_error(path + ": not a PNG image");
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  Image image;
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error(path + ": corrupt PNG image");
  }
  png_init_io(png, file.f);
  png_set_sig_bytes(png, 8);
  png_set_user_limits(png, kMaxSide, kMaxSide);
  png_read_info(png, info);
  const long long w = png_get_image_width(png, info), h = png_get_image_height(png, info);
  if (w * h > kMaxPixels) longjmp(png_jmpbuf(png), 1);
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_strip_alpha(png);
  png_set_gray_to_rgb(png);
  png_read_update_info(png, info);
  image = Image(int(w), int(h));
  for (int y = 0; y < image.height; ++y) png_read_row(png, image.pixel(0, y), nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

}  // namespace phonoscope::image
