#include "common/text.h"

#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace phonoscope::common {

std::string readTextFile(const std::string& path, const std::string& what, std::size_t max_bytes) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (!fs::exists(status)) throw std::runtime_error(path + ": no such file");
  if (!fs::is_regular_file(status)) throw std::runtime_error(path + ": is not a file");
  const auto size = fs::file_size(path, error);
  if (!error && size > max_bytes) {
    const std::string limit = max_bytes >= (std::size_t(1) << 20) ? std::to_string(max_bytes >> 20) + " MiB"
                                                                 : std::to_string(max_bytes) + " bytes";
    throw std::runtime_error(path + ": larger than " + limit + " (the limit for a " + what + ")");
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw std::runtime_error(path + ": cannot read");
  return text.str();
}

void requireReadableFile(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  if (!fs::exists(path)) throw std::runtime_error(path + ": " + what + " not found");
  if (!fs::is_regular_file(path)) throw std::runtime_error(path + ": " + what + " is not a file");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": " + what + " cannot be read");
}

bool looksLikeFileName(const std::string& text) {
  if (text.empty() || text.find_first_of(" \t\r\n") != std::string::npos) return false;
  if (text.find('/') != std::string::npos) return true;
  std::string lower = text;
  for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
  for (const char* ext : {".txt", ".text", ".lab", ".trn"})
    if (lower.size() > std::strlen(ext) && lower.compare(lower.size() - std::strlen(ext), std::string::npos, ext) == 0)
      return true;
  return false;
}

std::string withoutPath(const std::string& message, const std::string& path) {
  return message.rfind(path + ": ", 0) == 0 ? message.substr(path.size() + 2) : message;
}

std::string textOrFile(const std::string& argument) {
  std::error_code error;
  if (std::filesystem::is_regular_file(argument, error)) return readTextFile(argument, "text file");
  if (looksLikeFileName(argument))
    throw std::runtime_error(argument + ": file not found (give the text itself, in quotes, or a file that exists)");
  return argument;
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
  const double value = parseNumber(token, where);
  if (value != std::floor(value) || std::fabs(value) > 1e9)
    throw std::runtime_error(where + ": frame '" + token + "' is not a whole number");
  return static_cast<int>(value);
}

namespace {

// Whether `token` is decimal digits with an optional leading '-', and its value (false past
// the range of long long).
bool wholeNumber(const std::string& token, long long& value) {
  const std::size_t first = !token.empty() && token[0] == '-' ? 1 : 0;
  if (token.size() == first || token.size() - first > 18) return false;
  value = 0;
  for (std::size_t i = first; i < token.size(); ++i) {
    if (token[i] < '0' || token[i] > '9') return false;
    value = value * 10 + (token[i] - '0');
  }
  if (first) value = -value;
  return true;
}

}  // namespace

long long parseWhole(const std::string& token, const std::string& where, long long low, long long high) {
  long long value = 0;
  if (!wholeNumber(token, value) || value < low || value > high)
    throw std::runtime_error(where + ": '" + token + "' is not a whole number in " + std::to_string(low) + ".." +
                             std::to_string(high));
  return value;
}

Size parseSize(const std::string& text, const std::string& where, int max_side) {
  const std::size_t x = text.find('x');
  long long w = 0, h = 0;
  if (x == std::string::npos || !wholeNumber(text.substr(0, x), w) || !wholeNumber(text.substr(x + 1), h) ||
      w < 1 || h < 1 || w > max_side || h > max_side)
    throw std::runtime_error(where + ": '" + text + "' is not WIDTHxHEIGHT with sides of 1.." +
                             std::to_string(max_side) + " pixels");
  return {int(w), int(h)};
}

bool isUtf8(const std::string& text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned c = s[i];
    int extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xe ? 2 : (c >> 3) == 0x1e ? 3 : -1;
    if (extra < 0 || (extra > 0 && i + extra >= n)) return false;
    unsigned code = extra == 0 ? c : c & (0x3f >> extra);
    for (int k = 1; k <= extra; ++k) {
      if ((s[i + k] & 0xc0) != 0x80) return false;
      code = (code << 6) | (s[i + k] & 0x3f);
    }
    static const unsigned smallest[] = {0, 0x80, 0x800, 0x10000};
    if (code < smallest[extra] || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) return false;
    i += extra + 1;
  }
  return true;
}

void requireUtf8(const std::string& text, const std::string& what) {
  if (!isUtf8(text)) throw std::runtime_error(what + ": not UTF-8 text");
}

std::string trimmed(const std::string& text) {
  std::size_t a = 0, b = text.size();
  while (a < b && std::isspace(static_cast<unsigned char>(text[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(text[b - 1]))) --b;
  return text.substr(a, b - a);
}

}  // namespace phonoscope::common
