#include "fuzz/fuzz.h"

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace phonoscope::fuzz {

const std::string& folder() {
  struct Folder {
    std::string path = (std::filesystem::temp_directory_path() / ("phonoscope_fuzz_" + std::to_string(::getpid()))).string();
    Folder() { std::filesystem::create_directories(path); }
    ~Folder() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Folder made;
  return made.path;
}

std::string fileWith(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::string path = folder() + "/" + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return path;
}

}  // namespace phonoscope::fuzz
