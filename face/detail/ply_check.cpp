#include "face/detail/ply_check.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace phonoscope::face {

namespace {

constexpr std::size_t kMaxHeaderBytes = 64 * 1024;

struct Scalar {
  int bytes = 0;  // 0: not a PLY type
  bool integer = false, is_signed = false;
};

Scalar scalarType(const std::string& type) {
  static const std::map<std::string, Scalar> types{
      {"char", {1, true, true}},     {"int8", {1, true, true}},     {"uchar", {1, true, false}},
      {"uint8", {1, true, false}},   {"short", {2, true, true}},    {"int16", {2, true, true}},
      {"ushort", {2, true, false}},  {"uint16", {2, true, false}},  {"int", {4, true, true}},
      {"int32", {4, true, true}},    {"uint", {4, true, false}},    {"uint32", {4, true, false}},
      {"float", {4, false, true}},   {"float32", {4, false, true}}, {"double", {8, false, true}},
      {"float64", {8, false, true}}};
  const auto it = types.find(type);
  return it == types.end() ? Scalar{} : it->second;
}

struct Property {
  std::string name;
  bool list = false;
  Scalar length, value;  // length: lists only
};

struct Element {
  std::string name;
  std::uintmax_t count = 0;
  std::vector<Property> properties;

  // The least bytes of one item (the header's comment above).
  std::uintmax_t leastBytes(bool ascii) const {
    std::uintmax_t least = 0;
    for (const Property& p : properties) least += ascii ? 2 : p.list ? p.length.bytes : p.value.bytes;
    return least;
  }
};

struct Header {
  bool ascii = true, big_endian = false;
  std::uintmax_t bytes = 0;  // the header's length, end_header's line included
  std::vector<Element> elements;
};

Property readProperty(std::istringstream& words, const std::string& fail) {
  Property p;
  std::string type;
  words >> type;
  if (type == "list") {
    std::string length, value;
    words >> length >> value >> p.name;
    p.list = true, p.length = scalarType(length), p.value = scalarType(value);
    if (!p.length.bytes || !p.length.integer || !p.value.bytes || p.name.empty()) throw std::runtime_error(fail + "a bad list property");
    return p;
  }
  words >> p.name;
  p.value = scalarType(type);
  if (!p.value.bytes || p.name.empty()) throw std::runtime_error(fail + "a bad property \"" + type + "\"");
  return p;
}

// One header line into `header`; false at end_header. A line is printable ASCII words
// separated by spaces (other readers split on other whitespace, so a vertical tab or a NUL
// would make the line mean something else to OpenMesh than here).
bool readHeaderLine(std::string line, const std::string& fail, bool& format, Header& header) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  for (char c : line)
    if (c < 0x20 || c > 0x7e) throw std::runtime_error(fail + "a header line with a control character");
  std::istringstream words(line);
  std::string keyword;
  words >> keyword;
  if (keyword == "end_header") {
    if (!format) throw std::runtime_error(fail + "no format line");
    return false;
  }
  if (keyword == "format") {
    std::string kind, version;
    words >> kind >> version;
    if ((kind != "ascii" && kind != "binary_little_endian" && kind != "binary_big_endian") || version != "1.0" ||
        !(words >> std::ws).eof())
      throw std::runtime_error(fail + "unknown format \"" + kind + " " + version + "\"");
    header.ascii = kind == "ascii", header.big_endian = kind == "binary_big_endian", format = true;
  } else if (keyword == "element") {
    Element e;
    if (!(words >> e.name >> e.count) || !(words >> std::ws).eof()) throw std::runtime_error(fail + "an element without a name and a count");
    header.elements.push_back(e);
  } else if (keyword == "property") {
    if (header.elements.empty()) throw std::runtime_error(fail + "a property before any element");
    header.elements.back().properties.push_back(readProperty(words, fail));
    if (!(words >> std::ws).eof()) throw std::runtime_error(fail + "a property line with more words than a property");
  } else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty()) {
    throw std::runtime_error(fail + "unknown header line \"" + keyword + "\"");
  }
  return true;
}

Header readHeader(const std::string& file, const std::string& fail) {
  Header header;
  bool format = false, first = true;
  for (std::size_t at = 0; at < file.size() && at < kMaxHeaderBytes;) {
    const std::size_t end = file.find('\n', at);
    if (end == std::string::npos) break;
    const std::string line = file.substr(at, end - at);
    at = end + 1;
    if (first) {
      if (line != "ply" && line != "ply\r") throw std::runtime_error(fail + "not a PLY file");
      first = false;
    } else if (!readHeaderLine(line, fail, format, header)) {
      header.bytes = at;
      return header;
    }
  }
  throw std::runtime_error(fail + (first ? "not a PLY file" : "no end_header in its first 64 KiB"));
}

// The counts against the body's size, before the body is walked.
void checkCounts(const Header& header, std::uintmax_t body, const std::string& fail) {
  std::uintmax_t least = 0;  // no overflow: each term is at most `body`
  for (const Element& e : header.elements) {
    const std::uintmax_t item = e.leastBytes(header.ascii);
    if (e.count > 0 && item == 0) throw std::runtime_error(fail + "element " + e.name + " has no properties");
    if (item > 0 && e.count > body / item)
      throw std::runtime_error(fail + "element " + e.name + " counts " + std::to_string(e.count) + ", more than the file holds");
    least += e.count * item;
  }
  if (least > body) throw std::runtime_error(fail + "its elements need more than the file holds");
}

// The body's values in order, each read as its type says.
class BodyReader {
 public:
  BodyReader(const Header& header, const std::string& file, const std::string& fail)
      : ascii_(header.ascii), swap_(header.big_endian), at_(file.data() + header.bytes),
        end_(file.data() + file.size()), fail_(fail) {}

  double next(const Scalar& type) {
    const double value = ascii_ ? nextText() : nextBinary(type);
    if (type.integer && !wholeWithin(value, type)) throw std::runtime_error(fail_ + "a value out of its integer type's range");
    return value;
  }

 private:
  static bool wholeWithin(double v, const Scalar& type) {
    const double bits = 8.0 * type.bytes;
    const double lo = type.is_signed ? -std::pow(2.0, bits - 1) : 0, hi = std::pow(2.0, type.is_signed ? bits - 1 : bits) - 1;
    return v == std::floor(v) && v >= lo && v <= hi;
  }

  double nextText() {
    while (at_ < end_ && std::strchr(" \t\r\n", *at_)) ++at_;
    const char* start = at_;
    while (at_ < end_ && !std::strchr(" \t\r\n", *at_)) ++at_;
    if (start == at_) throw std::runtime_error(fail_ + "the body ends early");
    if (at_ - start > 64) throw std::runtime_error(fail_ + "a value that is not a number");
    const std::string token(start, at_);
    char* parsed = nullptr;
    const double value = std::strtod(token.c_str(), &parsed);
    if (parsed != token.c_str() + token.size()) throw std::runtime_error(fail_ + "a value that is not a number: \"" + token + "\"");
    return value;
  }

  double nextBinary(const Scalar& type) {
    if (end_ - at_ < type.bytes) throw std::runtime_error(fail_ + "the body ends early");
    unsigned char b[8];
    std::memcpy(b, at_, type.bytes);
    at_ += type.bytes;
    if (swap_) std::reverse(b, b + type.bytes);  // the host is little-endian (x86-64, ARM64)
    return decoded(b, type);
  }

  static double decoded(const unsigned char* b, const Scalar& type) {
    auto as = [b](auto v) { return std::memcpy(&v, b, sizeof v), double(v); };
    if (!type.integer) return type.bytes == 4 ? as(float()) : as(double());
    switch (type.bytes) {
      case 1: return type.is_signed ? as(std::int8_t()) : as(std::uint8_t());
      case 2: return type.is_signed ? as(std::int16_t()) : as(std::uint16_t());
      default: return type.is_signed ? as(std::int32_t()) : as(std::uint32_t());
    }
  }

  bool ascii_, swap_;
  const char* at_;
  const char* end_;
  const std::string& fail_;
};

bool isFaceIndices(const Element& e, const Property& p) {
  return e.name == "face" && p.list && (p.name == "vertex_indices" || p.name == "vertex_index");
}

void walkBody(const Header& header, const std::string& file, std::uintmax_t vertices, const std::string& fail) {
  BodyReader body(header, file, fail);
  for (const Element& e : header.elements)
    for (std::uintmax_t i = 0; i < e.count; ++i)
      for (const Property& p : e.properties) {
        if (!p.list) {
          body.next(p.value);
          continue;
        }
        const double length = body.next(p.length);
        if (length < 0 || length > double(kMaxPlyListLength))
          throw std::runtime_error(fail + e.name + " " + std::to_string(i) + " has a list of " + std::to_string(length) + " values");
        for (int k = 0; k < int(length); ++k) {
          const double value = body.next(p.value);
          if (isFaceIndices(e, p) && !(value >= 0 && value < double(vertices)))
            throw std::runtime_error(fail + "face " + std::to_string(i) + " names a vertex that does not exist");
        }
      }
}

// The file's first `limit` bytes (all of it by default).
std::string readBytes(const std::string& path, std::size_t limit = std::string::npos) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::string bytes;
  std::copy_n(std::istreambuf_iterator<char>(in), std::min<std::uintmax_t>(limit, std::filesystem::file_size(path)),
              std::back_inserter(bytes));
  return bytes;
}

std::uintmax_t vertexCount(const Header& header) {
  for (const Element& e : header.elements)
    if (e.name == "vertex") return e.count;
  return 0;
}

}  // namespace

std::string readCheckedPly(const std::string& path) {
  const std::string fail = path + ": PLY: ";
  std::string file = readBytes(path);
  const Header header = readHeader(file, fail);
  checkCounts(header, file.size() - header.bytes, fail);
  walkBody(header, file, vertexCount(header), fail);
  return file;
}

std::uintmax_t plyVertexCount(const std::string& path) {
  const std::string fail = path + ": PLY: ";
  const Header header = readHeader(readBytes(path, kMaxHeaderBytes), fail);
  checkCounts(header, std::filesystem::file_size(path) - header.bytes, fail);
  return vertexCount(header);
}

}  // namespace phonoscope::face
