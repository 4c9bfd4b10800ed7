// The keys file format: names, validation, JSON reading and writing, file dispatch.
#include "keys/keys.h"

#include "common/frames.h"
#include "common/text.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace phonoscope::keys {

using nlohmann::json;

const std::vector<std::string>& mouthPointNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (int i = 0; i < 12; ++i) n.push_back("outer_" + std::to_string(i));
    for (int i = 0; i < 8; ++i) n.push_back("inner_" + std::to_string(i));
    for (const char* extra : {"jaw", "outer_lower_corner_r", "outer_lower_corner_l",
                              "inner_lower_corner_r", "inner_lower_corner_l"})
      n.push_back(extra);
    for (const auto& [alias, canonical] : pointAliases()) n.push_back(alias);
    return n;
  }();
  return names;
}

const std::map<std::string, std::string>& pointAliases() {
  static const std::map<std::string, std::string> aliases = {
      {"corner_r", "outer_0"},        {"corner_l", "outer_6"},
      {"upper_outer_mid", "outer_3"}, {"lower_outer_mid", "outer_9"},
      {"upper_inner_mid", "inner_2"}, {"lower_inner_mid", "inner_6"}};
  return aliases;
}

bool naturalLess(const std::string& a, const std::string& b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
      size_t i2 = a.find_first_not_of("0123456789", i), j2 = b.find_first_not_of("0123456789", j);
      if (i2 == std::string::npos) i2 = a.size();
      if (j2 == std::string::npos) j2 = b.size();
      // Equal-length digit runs compare as text; a shorter run is a smaller number.
      std::string x = a.substr(i, i2 - i), y = b.substr(j, j2 - j);
      x.erase(0, std::min(x.find_first_not_of('0'), x.size() - 1));
      y.erase(0, std::min(y.find_first_not_of('0'), y.size() - 1));
      if (x.size() != y.size()) return x.size() < y.size();
      if (x != y) return x < y;
      i = i2, j = j2;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i, ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

void deriveAliases(MouthKey& key) {
  for (const auto& [alias, canonical] : pointAliases()) {
    auto a = key.points.find(alias), c = key.points.find(canonical);
    if (a != key.points.end() && c == key.points.end()) key.points[canonical] = a->second;
    if (c != key.points.end() && a == key.points.end()) key.points[alias] = c->second;
  }
}

namespace {

std::string number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return json(v).dump();
}

bool finite(const Eigen::Vector2d& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

// A finite point within kMaxCoordinate of the origin on each axis, else what is wrong with it.
std::string pointProblem(const Eigen::Vector2d& p) {
  if (!finite(p)) return "has a non-finite coordinate";
  if (std::abs(p.x()) > kMaxCoordinate || std::abs(p.y()) > kMaxCoordinate)
    return "has a coordinate past +-1000000, the limit of a key coordinate";
  return "";
}

void validateKey(const MouthKey& key, const KeySet& set, const std::string& where) {
  static const std::set<std::string> known(mouthPointNames().begin(), mouthPointNames().end());
  auto fail = [&](const std::string& problem) { throw std::runtime_error(where + problem); };
  if (key.frame < 0) fail("negative frame number");
  if (key.frame >= common::kMaxFrames) fail("frame past " + std::to_string(common::kMaxFrames - 1) + ", the limit of keys");
  double expected = key.frame / set.fps;
  if (!std::isfinite(key.time_s) || std::abs(key.time_s - expected) > 0.5 / set.fps)
    fail("time_s " + number(key.time_s) + " does not match frame " + std::to_string(key.frame) +
         " at " + number(set.fps) + " fps (" + number(expected) + " s)");
  for (const auto& [name, p] : key.points) {
    if (!known.count(name)) fail("unknown point name '" + name + "'");
    auto alias = pointAliases().find(name);
    if (alias != pointAliases().end() && key.points.count(alias->second)) continue;  // checked by its canonical name
    if (const std::string problem = pointProblem(p); !problem.empty()) fail("point " + name + " " + problem);
  }
  for (const auto& [alias, canonical] : pointAliases()) {
    auto a = key.points.find(alias), c = key.points.find(canonical);
    if (a != key.points.end() && c != key.points.end() &&
        !((a->second - c->second).norm() <= 1e-6))
      fail("point " + alias + " disagrees with " + canonical + " (the same point)");
  }
  for (const auto& [name, p] : key.reference) {
    if (name.rfind("ref_", 0) != 0) fail("reference point '" + name + "' must be named ref_*");
    if (const std::string problem = pointProblem(p); !problem.empty())
      fail("reference point " + name + " " + problem);
  }
  for (auto [label, value] : {std::pair{"width", key.width}, std::pair{"height", key.height}})
    if (value && !(*value >= 0 && *value <= kMaxCoordinate))
      fail(std::string(label) + " " + number(*value) + " is not a size in 0..1000000");
  if (key.points.empty() && key.reference.empty() && !key.width && !key.height)
    fail("has no points and no measures");
}

}  // namespace

void validateKeys(const KeySet& set, const std::string& origin) {
  auto fail = [&](const std::string& problem) { throw std::runtime_error(origin + ": " + problem); };
  if (!std::isfinite(set.fps) || set.fps <= 0) fail("frame rate must be positive, got " + number(set.fps));
  if (set.units != "px" && set.units != "mm") fail("units must be \"px\" or \"mm\", got \"" + set.units + "\"");
  bool sized = set.image_width != 0 || set.image_height != 0;
  if ((set.units == "px" || sized) && (set.image_width <= 0 || set.image_height <= 0))
    fail("image size must be positive, got " + std::to_string(set.image_width) + "x" +
         std::to_string(set.image_height));
  for (size_t i = 0; i < set.keys.size(); ++i) {
    const MouthKey& key = set.keys[i];
    std::string where = origin + ": key " + std::to_string(i) + " (frame " + std::to_string(key.frame) + "): ";
    if (i > 0 && key.frame == set.keys[i - 1].frame)
      throw std::runtime_error(where + "duplicates the frame of key " + std::to_string(i - 1));
    if (i > 0 && key.frame < set.keys[i - 1].frame)
      throw std::runtime_error(where + "out of order: after frame " +
                               std::to_string(set.keys[i - 1].frame) + " of key " + std::to_string(i - 1));
    validateKey(key, set, where);
  }
}

// ---- JSON ----

namespace {

// Values are written rounded to 1/1000 (pixel or mm) and times to the microsecond.
// Dividing by a whole number gives the double nearest the decimal, which prints short.
double rounded(double v, double per_unit) { return std::round(v * per_unit) / per_unit; }

json pointsJson(const NamedPoints& points) {
  json out = json::object();
  for (const auto& [name, p] : points) out[name] = {rounded(p.x(), 1e3), rounded(p.y(), 1e3)};
  return out;
}

// The names to write: canonical ones, aliases only where their canonical point is absent.
NamedPoints withoutDerivedAliases(const NamedPoints& points) {
  NamedPoints out = points;
  for (const auto& [alias, canonical] : pointAliases())
    if (out.count(canonical)) out.erase(alias);
  return out;
}

}  // namespace

json keysToJson(const KeySet& set) {
  json j = {{"format", "phonoscope-keys"}, {"version", 1}, {"fps", set.fps}, {"units", set.units}};
  if (set.image_width > 0) j["image_width"] = set.image_width;
  if (set.image_height > 0) j["image_height"] = set.image_height;
  if (!set.source.empty()) j["source"] = set.source;
  json keys = json::array();
  for (const MouthKey& key : set.keys) {
    json k = {{"frame", key.frame}, {"time_s", rounded(key.time_s, 1e6)}};
    if (!key.points.empty()) k["points"] = pointsJson(withoutDerivedAliases(key.points));
    if (!key.reference.empty()) k["reference"] = pointsJson(key.reference);
    if (key.width) k["width"] = rounded(*key.width, 1e3);
    if (key.height) k["height"] = rounded(*key.height, 1e3);
    keys.push_back(std::move(k));
  }
  j["keys"] = std::move(keys);
  return j;
}

std::string keysJsonText(const KeySet& set) {
  validateKeys(set, set.source.empty() ? "keys" : set.source);
  json j = keysToJson(set);
  // One key per block and one point per line, in natural name order, so that an
  // animator can read and edit the file by hand.
  std::ostringstream out;
  out << "{\n";
  for (const char* field : {"format", "version", "fps", "image_width", "image_height", "units", "source"})
    if (j.contains(field)) out << "  \"" << field << "\": " << j[field].dump() << ",\n";
  out << "  \"keys\": [";
  const json& keys = j["keys"];
  for (size_t i = 0; i < keys.size(); ++i) {
    const json& k = keys[i];
    out << (i ? ",\n" : "\n") << "    {\"frame\": " << k["frame"].dump()
        << ", \"time_s\": " << k["time_s"].dump();
    for (const char* group : {"points", "reference"}) {
      if (!k.contains(group)) continue;
      std::vector<std::string> names;
      for (auto it = k[group].begin(); it != k[group].end(); ++it) names.push_back(it.key());
      std::sort(names.begin(), names.end(), naturalLess);
      out << ",\n     \"" << group << "\": {";
      for (size_t n = 0; n < names.size(); ++n)
        out << (n ? ",\n       " : "") << json(names[n]).dump() << ": " << k[group][names[n]].dump();
      out << "}";
    }
    for (const char* measure : {"width", "height"})
      if (k.contains(measure)) out << ",\n     \"" << measure << "\": " << k[measure].dump();
    out << "}";
  }
  out << (keys.empty() ? "]\n}\n" : "\n  ]\n}\n");
  return out.str();
}

namespace {

Eigen::Vector2d pointFromJson(const json& v, const std::string& where, const std::string& name) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    throw std::runtime_error(where + "point " + name + " is not [x, y] (two numbers)");
  return {v[0].get<double>(), v[1].get<double>()};
}

NamedPoints pointsFromJson(const json& v, const std::string& where, const char* group) {
  if (!v.is_object()) throw std::runtime_error(where + group + " is not an object of named points");
  NamedPoints out;
  for (auto it = v.begin(); it != v.end(); ++it) out[it.key()] = pointFromJson(it.value(), where, it.key());
  return out;
}

MouthKey keyFromJson(const json& k, size_t index, double fps, const std::string& origin) {
  std::string where = origin + ": key " + std::to_string(index) + ": ";
  if (!k.is_object()) throw std::runtime_error(where + "not an object");
  if (!k.contains("frame") || !k["frame"].is_number_integer() || k["frame"].get<long long>() < 0 ||
      k["frame"].get<long long>() >= common::kMaxFrames)
    throw std::runtime_error(where + "needs a whole \"frame\" in 0.." + std::to_string(common::kMaxFrames - 1));
  MouthKey key;
  key.frame = k["frame"].get<int>();
  where = origin + ": key " + std::to_string(index) + " (frame " + std::to_string(key.frame) + "): ";
  key.time_s = key.frame / fps;
  for (auto it = k.begin(); it != k.end(); ++it) {
    const std::string& field = it.key();
    const json& v = it.value();
    if (field == "frame") continue;
    if (field == "points" || field == "reference") {
      (field == "points" ? key.points : key.reference) = pointsFromJson(v, where, field.c_str());
    } else if (field == "time_s" || field == "width" || field == "height") {
      if (!v.is_number()) throw std::runtime_error(where + field + " is not a number");
      double x = v.get<double>();
      if (field == "time_s") key.time_s = x;
      else (field == "width" ? key.width : key.height) = x;
    } else {
      throw std::runtime_error(where + "unknown field \"" + field + "\"");
    }
  }
  deriveAliases(key);
  return key;
}

}  // namespace

KeySet keysFromJson(const json& j, const std::string& origin) {
  auto fail = [&](const std::string& problem) { throw std::runtime_error(origin + ": " + problem); };
  if (!j.is_object() || !j.contains("format") || j["format"] != "phonoscope-keys")
    fail("not a phonoscope keys file (needs \"format\": \"phonoscope-keys\")");
  if (!j.contains("version") || j["version"] != 1) fail("unsupported keys format version " +
                                                        (j.contains("version") ? j["version"].dump() : "(none)"));
  KeySet set;
  static const std::set<std::string> fields = {"format", "version", "fps", "image_width", "image_height",
                                               "units", "source", "keys"};
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!fields.count(it.key())) fail("unknown field \"" + it.key() + "\"");
  if (!j.contains("fps") || !j["fps"].is_number()) fail("needs a number \"fps\"");
  set.fps = j["fps"].get<double>();
  for (auto [field, target] : {std::pair{"image_width", &set.image_width}, std::pair{"image_height", &set.image_height}})
    if (j.contains(field)) {
      if (!j[field].is_number_integer() || std::abs(j[field].get<double>()) > kMaxCoordinate)
        fail(std::string(field) + " is not a whole number in 1..1000000");
      *target = j[field].get<int>();
      if (*target == 0) fail("image size must be positive, got " + std::string(field) + " 0");
    }
  if (j.contains("units")) {
    if (!j["units"].is_string()) fail("units is not a string");
    set.units = j["units"].get<std::string>();
  }
  if (j.contains("source")) {
    if (!j["source"].is_string()) fail("source is not a string");
    set.source = j["source"].get<std::string>();
  }
  if (!j.contains("keys") || !j["keys"].is_array()) fail("needs an array \"keys\"");
  if (!std::isfinite(set.fps) || set.fps <= 0) fail("frame rate must be positive, got " + number(set.fps));
  for (size_t i = 0; i < j["keys"].size(); ++i) set.keys.push_back(keyFromJson(j["keys"][i], i, set.fps, origin));
  validateKeys(set, origin);
  return set;
}

KeySet readKeysFile(const std::string& path, const CsvOptions& csv) {
  common::requireReadableFile(path, "keys file");
  const std::string text = common::readTextFile(path, "keys file");
  size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) throw std::runtime_error(path + ": empty file, not a keys file");
  if (text[first] != '{') return keysFromCsv(text, path, csv);
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // syntax errors; numbers too large to be finite
    throw std::runtime_error(path + ": not valid JSON (" + e.what() + ")");
  }
  return keysFromJson(j, path);
}

}  // namespace phonoscope::keys
