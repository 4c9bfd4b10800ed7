// JSON form of an analysis: {"fps","duration_s","accents","pauses","voiced","opening"},
// laid out one accent or interval per line and the per-frame opening on one line.
#include "audio/audio.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace phonoscope::audio {
namespace {

using Json = nlohmann::ordered_json;

// Rounded to `decimals` places (exact short decimals in the output).
double rounded(double value, int decimals) {
  double scale = std::pow(10.0, decimals);
  return std::round(value * scale) / scale;
}

// A JSON array with one element per line.
std::string linedArray(const std::vector<Json>& items) {
  if (items.empty()) return "[]";
  std::string out = "[\n";
  for (size_t i = 0; i < items.size(); ++i)
    out += "  " + items[i].dump() + (i + 1 < items.size() ? ",\n" : "\n");
  return out + " ]";
}

std::vector<Json> intervalsJson(const std::vector<Interval>& intervals) {
  std::vector<Json> out;
  for (const Interval& i : intervals)
    out.push_back({{"start_s", rounded(i.start_s, 4)}, {"end_s", rounded(i.end_s, 4)}});
  return out;
}

}  // namespace

std::string analysisJson(const Analysis& a) {
  std::vector<Json> accents;
  for (const Accent& accent : a.accents)
    accents.push_back({{"time_s", rounded(accent.time_s, 4)},
                       {"frame", accent.frame},
                       {"strength", rounded(accent.strength, 3)},
                       {"onset_s", rounded(accent.onset_s, 4)}});
  Json opening = Json::array();
  for (double v : a.opening) opening.push_back(rounded(v, 3));
  return "{\n \"fps\": " + Json(a.fps).dump() +
         ",\n \"duration_s\": " + Json(rounded(a.duration_s, 4)).dump() +
         ",\n \"accents\": " + linedArray(accents) +
         ",\n \"pauses\": " + linedArray(intervalsJson(a.pauses)) +
         ",\n \"voiced\": " + linedArray(intervalsJson(a.voiced)) +
         ",\n \"opening\": " + opening.dump() + "\n}\n";
}

}  // namespace phonoscope::audio
