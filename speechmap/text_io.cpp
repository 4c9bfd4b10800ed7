#include "speechmap/text_io.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace phonoscope::speechmap::detail {

std::string readTextFile(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw std::runtime_error(path + ": no such file");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw std::runtime_error(path + ": cannot read");
  return text.str();
}

void writeTextFileAtomically(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    if (!out.flush()) {
      std::remove(temporary.c_str());
      throw std::runtime_error(path + ": cannot write");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::remove(temporary.c_str());
    throw std::runtime_error(path + ": cannot write (" + error.message() + ")");
  }
}

double parseNumber(const std::string& token, const std::string& where) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(token, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != token.size() || !std::isfinite(value))
    throw std::runtime_error(where + ": bad number '" + token + "'");
  return value;
}

int parseFrame(const std::string& token, const std::string& where) {
  double value = parseNumber(token, where);
  if (value != std::floor(value) || std::fabs(value) > 1e9)
    throw std::runtime_error(where + ": frame '" + token + "' is not a whole number");
  return static_cast<int>(value);
}

}  // namespace phonoscope::speechmap::detail
