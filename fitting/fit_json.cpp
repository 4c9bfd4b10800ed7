// The fit file: fitted tensions per key, as JSON (format "phonoscope-fit", version 1).
#include "fitting/fit.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace phonoscope::fitting {

using nlohmann::json;

namespace {

double rounded(double v, double step) { return std::round(v / step) * step; }

const char* mappingName(Mapping m) {
  switch (m) {
    case Mapping::kLandmarks: return "landmarks";
    case Mapping::kNeutral: return "neutral";
    case Mapping::kMeasures: return "measures";
  }
  return "";
}

json keyJson(const KeyFit& k) {
  json tensions = json::object();
  for (const std::string& name : face::mouthParameters()) {
    auto it = k.tensions.find(name);
    if (it != k.tensions.end()) tensions[name] = rounded(it->second, 1e-5);
  }
  json j = {{"frame", k.frame},
            {"time_s", rounded(k.time_s, 1e-6)},
            {"tensions", tensions},
            {"residual_mm", rounded(k.residual_mm, 1e-4)},
            {"residual_pct", rounded(k.residual_pct, 1e-4)},
            {"converged", k.converged},
            {"iterations", k.iterations}};
  if (!k.problem.empty()) j["problem"] = k.problem;
  return j;
}

}  // namespace

json fitToJson(const FitResult& r) {
  json keys = json::array();
  for (const KeyFit& k : r.keys) keys.push_back(keyJson(k));
  json j = {{"format", "phonoscope-fit"}, {"version", 1}, {"mapping", mappingName(r.mapping)}};
  if (r.neutral_frame) j["neutral_frame"] = *r.neutral_frame;
  j["summary"] = {{"keys", r.keys.size()},
                  {"median_residual_pct", rounded(r.summary.median_residual_pct, 1e-4)},
                  {"worst_residual_pct", rounded(r.summary.worst_residual_pct, 1e-4)},
                  {"worst_frame", r.summary.worst_frame},
                  {"unconverged", r.summary.unconverged},
                  {"mean_iterations", rounded(r.summary.mean_iterations, 1e-3)}};
  j["keys"] = std::move(keys);
  return j;
}

std::string fitJsonText(const FitResult& r) {
  // One key per line, so that the file reads (and diffs) key by key.
  json j = fitToJson(r);
  std::ostringstream out;
  out << "{\n";
  for (const char* field : {"format", "version", "mapping", "neutral_frame", "summary"})
    if (j.contains(field)) out << "  \"" << field << "\": " << j[field].dump() << ",\n";
  out << "  \"keys\": [";
  for (size_t i = 0; i < j["keys"].size(); ++i) out << (i ? ",\n    " : "\n    ") << j["keys"][i].dump();
  out << (j["keys"].empty() ? "]\n}\n" : "\n  ]\n}\n");
  return out.str();
}

FitResult fitFromJson(const json& j, const std::string& origin) {
  auto fail = [&](const std::string& problem) { throw std::runtime_error(origin + ": " + problem); };
  if (!j.is_object() || j.value("format", "") != "phonoscope-fit")
    fail("not a phonoscope fit file (needs \"format\": \"phonoscope-fit\")");
  if (j.value("version", 0) != 1) fail("unsupported fit format version");
  if (!j.contains("keys") || !j["keys"].is_array()) fail("needs an array \"keys\"");
  FitResult r;
  const std::string mapping = j.value("mapping", "neutral");
  if (mapping == "landmarks") r.mapping = Mapping::kLandmarks;
  else if (mapping == "measures") r.mapping = Mapping::kMeasures;
  else if (mapping != "neutral") fail("unknown mapping \"" + mapping + "\"");
  if (j.contains("neutral_frame") && j["neutral_frame"].is_number_integer()) r.neutral_frame = j["neutral_frame"].get<int>();
  const std::set<std::string> names(face::mouthParameters().begin(), face::mouthParameters().end());
  for (size_t i = 0; i < j["keys"].size(); ++i) {
    const json& k = j["keys"][i];
    const std::string where = "key " + std::to_string(i) + ": ";
    if (!k.is_object() || !k.contains("frame") || !k["frame"].is_number_integer())
      fail(where + "needs an integer \"frame\"");
    KeyFit fit;
    fit.frame = k["frame"].get<int>();
    if (!r.keys.empty() && fit.frame <= r.keys.back().frame)
      fail(where + "frame " + std::to_string(fit.frame) + " is not after frame " + std::to_string(r.keys.back().frame));
    if (!k.contains("tensions") || !k["tensions"].is_object()) fail(where + "needs an object \"tensions\"");
    for (auto it = k["tensions"].begin(); it != k["tensions"].end(); ++it) {
      if (!names.count(it.key())) fail(where + "unknown tension \"" + it.key() + "\"");
      if (!it.value().is_number()) fail(where + "tension " + it.key() + " is not a number");
      double v = it.value().get<double>();
      if (!(v >= 0 && v <= 1)) fail(where + "tension " + it.key() + " is outside 0..1");
      fit.tensions[it.key()] = v;
    }
    auto number = [&](const char* field) {
      if (!k.contains(field) || !k[field].is_number()) fail(where + "needs a number \"" + field + "\"");
      return k[field].get<double>();
    };
    fit.time_s = number("time_s");
    fit.residual_mm = number("residual_mm");
    fit.residual_pct = number("residual_pct");
    if (!k.contains("converged") || !k["converged"].is_boolean()) fail(where + "needs a boolean \"converged\"");
    fit.converged = k["converged"].get<bool>();
    fit.iterations = k.value("iterations", 0);
    fit.problem = k.value("problem", "");
    r.keys.push_back(std::move(fit));
  }
  r.summary = summarise(r.keys);
  return r;
}

FitResult readFitFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the fit file");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": not valid JSON (" + std::string(e.what()) + ")");
  }
  return fitFromJson(j, path);
}

}  // namespace phonoscope::fitting
