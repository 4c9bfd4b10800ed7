#include "face/detail/ply_header.h"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace phonoscope::face {

namespace {

constexpr std::size_t kMaxHeaderBytes = 64 * 1024;

// The bytes of a PLY scalar type, 0 for a name that is none.
std::uintmax_t scalarBytes(const std::string& type) {
  static const std::map<std::string, std::uintmax_t> bytes{
      {"char", 1},   {"uchar", 1},  {"int8", 1},    {"uint8", 1},   {"short", 2},  {"ushort", 2},
      {"int16", 2},  {"uint16", 2}, {"int", 4},     {"uint", 4},    {"int32", 4},  {"uint32", 4},
      {"float", 4},  {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = bytes.find(type);
  return it == bytes.end() ? 0 : it->second;
}

struct Element {
  std::string name;
  std::uintmax_t count = 0;
  std::uintmax_t least_bytes = 0;  // per element, as the header's comment says
};

// The least bytes of one more property of the current element, from the words after
// "property"; throws `fail` on a bad type.
std::uintmax_t propertyBytes(std::istringstream& words, bool ascii, const std::string& fail) {
  std::string type, count_type, item_type, name;
  words >> type;
  if (type == "list") {
    words >> count_type >> item_type >> name;
    if (!scalarBytes(count_type) || !scalarBytes(item_type) || name.empty()) throw std::runtime_error(fail + "a bad list property");
    return ascii ? 2 : scalarBytes(count_type);
  }
  words >> name;
  if (!scalarBytes(type) || name.empty()) throw std::runtime_error(fail + "a bad property \"" + type + "\"");
  return ascii ? 2 : scalarBytes(type);
}

// Reads the header's lines into its elements; returns the header's length in bytes.
std::uintmax_t readHeader(std::istream& in, const std::string& fail, std::vector<Element>& elements, bool& ascii) {
  std::string line;
  if (!std::getline(in, line) || (line != "ply" && line != "ply\r")) throw std::runtime_error(fail + "not a PLY file");
  std::uintmax_t length = line.size() + 1;
  bool format = false;
  while (std::getline(in, line)) {
    length += line.size() + 1;
    if (length > kMaxHeaderBytes) throw std::runtime_error(fail + "longer than 64 KiB");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "end_header") {
      if (!format) throw std::runtime_error(fail + "no format line");
      return length;
    }
    if (keyword == "format") {
      std::string kind, version;
      words >> kind >> version;
      if ((kind != "ascii" && kind != "binary_little_endian" && kind != "binary_big_endian") || version != "1.0")
        throw std::runtime_error(fail + "unknown format \"" + kind + " " + version + "\"");
      ascii = kind == "ascii", format = true;
    } else if (keyword == "element") {
      Element e;
      if (!(words >> e.name >> e.count) || !(words >> std::ws).eof()) throw std::runtime_error(fail + "an element without a name and a count");
      elements.push_back(e);
    } else if (keyword == "property") {
      if (elements.empty()) throw std::runtime_error(fail + "a property before any element");
      elements.back().least_bytes += propertyBytes(words, ascii, fail);
    } else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty()) {
      throw std::runtime_error(fail + "unknown line \"" + keyword + "\"");
    }
  }
  throw std::runtime_error(fail + "no end_header");
}

}  // namespace

std::uintmax_t checkPlyHeader(const std::string& path) {
  const std::string fail = path + ": PLY header: ";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::vector<Element> elements;
  bool ascii = true;
  const std::uintmax_t header = readHeader(in, fail, elements, ascii);
  const std::uintmax_t body = std::filesystem::file_size(path) - header;
  std::uintmax_t least = 0;  // no overflow: each term is at most `body`
  for (const Element& e : elements) {
    if (e.count > 0 && e.least_bytes == 0) throw std::runtime_error(fail + "element " + e.name + " has no properties");
    if (e.least_bytes > 0 && e.count > body / e.least_bytes)
      throw std::runtime_error(fail + "element " + e.name + " counts " + std::to_string(e.count) + ", more than the file holds");
    least += e.count * e.least_bytes;
  }
  if (least > body) throw std::runtime_error(fail + "its elements need more than the file holds");
  for (const Element& e : elements)
    if (e.name == "vertex") return e.count;
  return 0;
}

}  // namespace phonoscope::face
