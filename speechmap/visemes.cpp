#include "speechmap/visemes.h"

#include "common/text.h"
#include "speechmap/visemes_embedded.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace phonoscope::speechmap {

using nlohmann::json;

namespace {

std::string arpabetKey(const std::string& phone) {
  std::string key;
  for (char c : phone)
    if (!std::isdigit(static_cast<unsigned char>(c)))
      key += char(std::toupper(static_cast<unsigned char>(c)));
  return key;
}

std::map<std::string, std::string> classMap(const json& doc, const char* field,
                                            const VisemeTable& table, const std::string& name,
                                            bool arpabet) {
  std::map<std::string, std::string> out;
  if (!doc.contains(field)) return out;
  if (!doc[field].is_object())
    throw std::runtime_error(name + ": '" + field + "' must map labels to class names");
  for (const auto& [label, cls] : doc[field].items()) {
    if (!cls.is_string() || !table.classes.count(cls.get<std::string>()))
      throw std::runtime_error(name + ": " + field + " '" + label + "' names no known class");
    out[arpabet ? arpabetKey(label) : label] = cls.get<std::string>();
  }
  return out;
}

VisemeClass readClass(const json& value, const std::string& where,
                      const std::vector<std::string>& parameters) {
  if (!value.is_object() || !value.contains("tensions") || !value["tensions"].is_object())
    throw std::runtime_error(where + ": expected {\"dominance\":..,\"tensions\":{..}}");
  VisemeClass cls;
  if (value.contains("dominance")) {
    if (!value["dominance"].is_number() || !(value["dominance"].get<double>() > 0))
      throw std::runtime_error(where + ": dominance must be a number > 0");
    cls.dominance = value["dominance"].get<double>();
  }
  for (const auto& [parameter, tension] : value["tensions"].items()) {
    if (std::find(parameters.begin(), parameters.end(), parameter) == parameters.end())
      throw std::runtime_error(where + ": unknown parameter '" + parameter + "'");
    if (!tension.is_number() || tension.get<double>() < 0 || tension.get<double>() > 1)
      throw std::runtime_error(where + ": " + parameter + " must be a tension in 0..1");
    cls.tensions[parameter] = tension.get<double>();
  }
  return cls;
}

double number(const json& value, const char* field, double low, double high, double fallback, const std::string& where) {
  if (!value.contains(field)) return fallback;
  const json& v = value[field];
  if (!v.is_number() || !(v.get<double>() >= low && v.get<double>() <= high))
    throw std::runtime_error(where + ": '" + field + "' must be a number in " + json(low).dump() + ".." +
                             json(high).dump());
  return v.get<double>();
}

VisemeTiming readTiming(const json& value, const std::string& where) {
  if (!value.is_object()) throw std::runtime_error(where + ": expected an object");
  const VisemeTiming d;
  VisemeTiming t;
  t.lead_s = number(value, "lead_s", -0.5, 0.5, d.lead_s, where);
  t.min_closed_frames = int(number(value, "min_closed_frames", 1, 25, d.min_closed_frames, where));
  t.articulation = number(value, "articulation", 0, 2, d.articulation, where);
  if (value.contains("coarticulation")) {
    if (!value["coarticulation"].is_boolean()) throw std::runtime_error(where + ": 'coarticulation' must be true or false");
    t.coarticulation = value["coarticulation"].get<bool>();
  }
  t.anticipation_per_s = number(value, "anticipation_per_s", 0.1, 1000, d.anticipation_per_s, where);
  t.carryover_per_s = number(value, "carryover_per_s", 0.1, 1000, d.carryover_per_s, where);
  t.loudness_gain = number(value, "loudness_gain", -10, 10, d.loudness_gain, where);
  t.duration_gain = number(value, "duration_gain", -100, 100, d.duration_gain, where);
  return t;
}

double rounded(double v) { return std::round(v * 1000) / 1000; }

}  // namespace

std::string formatVisemeTable(const VisemeTable& table) {
  nlohmann::ordered_json doc;
  doc["about"] = table.about;
  const VisemeTiming& t = table.timing;
  doc["timing"] = {{"lead_s", rounded(t.lead_s)},
                   {"min_closed_frames", t.min_closed_frames},
                   {"articulation", rounded(t.articulation)},
                   {"coarticulation", t.coarticulation},
                   {"anticipation_per_s", rounded(t.anticipation_per_s)},
                   {"carryover_per_s", rounded(t.carryover_per_s)},
                   {"loudness_gain", rounded(t.loudness_gain)},
                   {"duration_gain", rounded(t.duration_gain)}};
  doc["parameters"] = table.parameters;
  for (const auto& [name, cls] : table.classes) {
    nlohmann::ordered_json tensions = nlohmann::ordered_json::object();
    for (const auto& [p, v] : cls.tensions)
      if (rounded(v) != 0) tensions[p] = rounded(v);
    doc["classes"][name] = {{"dominance", rounded(cls.dominance)}, {"tensions", tensions}};
  }
  doc["phones"] = table.phones;
  doc["rhubarb"] = table.rhubarb;
  return doc.dump(2) + "\n";
}

std::string VisemeTable::classOf(const std::string& phone) const {
  if (phone.rfind("rhubarb:", 0) == 0) {
    auto it = rhubarb.find(phone.substr(8));
    return it == rhubarb.end() ? "" : it->second;
  }
  if (classes.count(phone)) return phone;
  auto it = phones.find(arpabetKey(phone));
  return it == phones.end() ? "" : it->second;
}

std::map<std::string, double> VisemeTable::preset(const std::string& class_name) const {
  std::map<std::string, double> values;
  for (const std::string& p : parameters) values[p] = 0.0;
  auto it = classes.find(class_name);
  if (it != classes.end())
    for (const auto& [p, v] : it->second.tensions) values[p] = v;
  return values;
}

VisemeTable parseVisemeTable(const std::string& json_text, const std::string& name) {
  json doc = json::parse(json_text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object())
    throw std::runtime_error(name + ": not a JSON viseme table");
  VisemeTable table;
  if (!doc.contains("parameters") || !doc["parameters"].is_array() || doc["parameters"].empty())
    throw std::runtime_error(name + ": 'parameters' must list the mouth parameters");
  for (const json& p : doc["parameters"]) {
    if (!p.is_string()) throw std::runtime_error(name + ": 'parameters' must hold names");
    table.parameters.push_back(p.get<std::string>());
  }
  if (!doc.contains("classes") || !doc["classes"].is_object())
    throw std::runtime_error(name + ": 'classes' must map class names to presets");
  for (const auto& [cls, value] : doc["classes"].items())
    table.classes[cls] = readClass(value, name + ": class '" + cls + "'", table.parameters);
  if (doc.contains("about") && doc["about"].is_string()) table.about = doc["about"].get<std::string>();
  if (doc.contains("timing")) table.timing = readTiming(doc["timing"], name + ": timing");
  if (!table.classes.count("rest")) throw std::runtime_error(name + ": no 'rest' class");
  table.phones = classMap(doc, "phones", table, name, true);
  table.rhubarb = classMap(doc, "rhubarb", table, name, false);
  return table;
}

VisemeTable readVisemeTable(const std::string& path) {
  return parseVisemeTable(common::readTextFile(path), path);
}

const VisemeTable& defaultVisemeTable() {
  static const VisemeTable table =
      parseVisemeTable(detail::kEmbeddedVisemes, "corpora/visemes.json (built in)");
  return table;
}

std::vector<std::string> unknownPhones(const std::vector<std::string>& phones,
                                       const VisemeTable& table) {
  std::vector<std::string> unknown;
  for (const std::string& p : phones)
    if (table.classOf(p).empty() && std::find(unknown.begin(), unknown.end(), p) == unknown.end())
      unknown.push_back(p);
  return unknown;
}

}  // namespace phonoscope::speechmap
