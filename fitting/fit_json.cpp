// The fit file: fitted tensions per key, as JSON (format "phonoscope-fit", version 1).
#include "fitting/fit.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>

namespace phonoscope::fitting {

using json = nlohmann::ordered_json;  // fields in the order written

namespace {

// v to `digits` decimals (dividing, so that the double printed is the short decimal).
double rounded(double v, int digits) {
  const double scale = std::pow(10.0, digits);
  return std::round(v * scale) / scale;
}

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
    if (it != k.tensions.end()) tensions[name] = rounded(it->second, 5);
  }
  json j = {{"frame", k.frame},
            {"time_s", rounded(k.time_s, 6)},
            {"tensions", tensions},
            {"residual_mm", rounded(k.residual_mm, 4)},
            {"residual_pct", rounded(k.residual_pct, 4)},
            {"converged", k.converged},
            {"iterations", k.iterations}};
  if (!k.problem.empty()) j["problem"] = k.problem;
  return j;
}

}  // namespace

nlohmann::ordered_json fitToJson(const FitResult& r) {
  json keys = json::array();
  for (const KeyFit& k : r.keys) keys.push_back(keyJson(k));
  json j = {{"format", "phonoscope-fit"}, {"version", 1}, {"mapping", mappingName(r.mapping)}};
  if (r.neutral_frame) j["neutral_frame"] = *r.neutral_frame;
  j["summary"] = {{"keys", r.keys.size()},
                  {"median_residual_pct", rounded(r.summary.median_residual_pct, 4)},
                  {"worst_residual_pct", rounded(r.summary.worst_residual_pct, 4)},
                  {"worst_frame", r.summary.worst_frame},
                  {"unconverged", r.summary.unconverged},
                  {"mean_iterations", rounded(r.summary.mean_iterations, 3)}};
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

}  // namespace phonoscope::fitting
