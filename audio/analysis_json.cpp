// JSON form of an analysis: {"fps","duration_s","accents","pauses","voiced","opening"}.
#include "audio/audio.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace phonoscope::audio {
namespace {

// Rounded to `decimals` places (exact short decimals in the output).
double rounded(double value, int decimals) {
  double scale = std::pow(10.0, decimals);
  return std::round(value * scale) / scale;
}

nlohmann::ordered_json intervalsJson(const std::vector<Interval>& intervals) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const Interval& i : intervals)
    out.push_back({{"start_s", rounded(i.start_s, 4)}, {"end_s", rounded(i.end_s, 4)}});
  return out;
}

}  // namespace

std::string analysisJson(const Analysis& a) {
  nlohmann::ordered_json out;
  out["fps"] = a.fps;
  out["duration_s"] = rounded(a.duration_s, 4);
  out["accents"] = nlohmann::ordered_json::array();
  for (const Accent& accent : a.accents)
    out["accents"].push_back({{"time_s", rounded(accent.time_s, 4)},
                              {"frame", accent.frame},
                              {"strength", rounded(accent.strength, 3)}});
  out["pauses"] = intervalsJson(a.pauses);
  out["voiced"] = intervalsJson(a.voiced);
  out["opening"] = nlohmann::ordered_json::array();
  for (double v : a.opening) out["opening"].push_back(rounded(v, 3));
  return out.dump(1) + "\n";
}

}  // namespace phonoscope::audio
