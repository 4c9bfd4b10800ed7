#include "image/image.h"

#include <stb_image.h>

#include <memory>
#include <stdexcept>

namespace phonoscope::image {

namespace {

const stbi_uc* bytesOf(const std::string& file) { return reinterpret_cast<const stbi_uc*>(file.data()); }

}  // namespace

std::string textureFileMime(const std::string& file) {
  if (file.size() > 8 && file.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) return "image/png";
  if (file.size() > 3 && file.compare(0, 3, "\xFF\xD8\xFF") == 0) return "image/jpeg";
  return "";
}

TextureSize textureFileSize(const std::string& file, const std::string& what) {
  if (textureFileMime(file).empty()) throw std::runtime_error(what + ": not a PNG or JPEG image");
  if (file.size() > kMaxTextureFileBytes)
    throw std::runtime_error(what + ": image file over " + std::to_string(kMaxTextureFileBytes >> 20) + " MiB");
  int width = 0, height = 0, channels = 0;
  if (!stbi_info_from_memory(bytesOf(file), int(file.size()), &width, &height, &channels))
    throw std::runtime_error(what + ": unreadable image (" + stbi_failure_reason() + ")");
  if (width < 1 || height < 1 || width > kMaxTextureSide || height > kMaxTextureSide)
    throw std::runtime_error(what + ": image of " + std::to_string(width) + "x" + std::to_string(height) +
                             " pixels, past the texture limit of " + std::to_string(kMaxTextureSide) + " a side");
  return {width, height};
}

Image decodeTextureFile(const std::string& file, const std::string& what) {
  const TextureSize size = textureFileSize(file, what);
  int width = 0, height = 0, channels = 0;
  std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
      stbi_load_from_memory(bytesOf(file), int(file.size()), &width, &height, &channels, 3), stbi_image_free);
  if (!pixels || width != size.width || height != size.height)
    throw std::runtime_error(what + ": unreadable image (" + stbi_failure_reason() + ")");
  Image image;
  image.width = width, image.height = height;
  image.rgb.assign(pixels.get(), pixels.get() + std::size_t(width) * height * 3);
  return image;
}

}  // namespace phonoscope::image
