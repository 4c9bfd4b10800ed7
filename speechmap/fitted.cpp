#include "speechmap/fitted.h"

#include "common/frames.h"
#include "common/statistics.h"
#include "common/text.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phonoscope::speechmap {

using nlohmann::json;

namespace {

FittedKey readKey(const json& k, const std::string& where) {
  const auto fail = [&](const std::string& problem) { throw std::runtime_error(where + ": " + problem); };
  if (!k.is_object()) fail("expected an object");
  FittedKey key;
  if (!k.contains("frame") || !k["frame"].is_number_integer() || k["frame"].get<long long>() < 0 ||
      k["frame"].get<long long>() >= common::kMaxFrames)
    fail("'frame' must be a whole number in 0.." + std::to_string(common::kMaxFrames - 1));
  key.frame = k["frame"].get<int>();
  if (k.contains("time_s")) {
    if (!k["time_s"].is_number() || !std::isfinite(k["time_s"].get<double>()) || k["time_s"].get<double>() < 0)
      fail("'time_s' must be a time >= 0");
    key.time_s = k["time_s"].get<double>();
  }
  if (!k.contains("tensions") || !k["tensions"].is_object()) fail("'tensions' must be an object");
  for (const auto& [name, v] : k["tensions"].items()) {
    if (!v.is_number() || !(v.get<double>() >= 0 && v.get<double>() <= 1))
      fail("tension '" + name + "' must be in 0..1");
    key.tensions[name] = v.get<double>();
  }
  if (k.contains("residual_mm") && k["residual_mm"].is_number()) key.residual_mm = k["residual_mm"].get<double>();
  if (k.contains("converged") && k["converged"].is_boolean()) key.converged = k["converged"].get<bool>();
  return key;
}

// x[f] - x[f - 1] (0 for the first frame).
std::vector<double> changes(const std::vector<double>& x) {
  std::vector<double> d(x.size(), 0.0);
  for (std::size_t f = 1; f < x.size(); ++f) d[f] = x[f] - x[f - 1];
  return d;
}

}  // namespace

std::vector<FittedKey> parseFittedKeys(const std::string& json_text, const std::string& name) {
  json doc = json::parse(json_text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object() || !doc.contains("keys") || !doc["keys"].is_array())
    throw std::runtime_error(name + ": not a fit file (expected {\"keys\":[...]})");
  std::vector<FittedKey> keys;
  for (std::size_t i = 0; i < doc["keys"].size(); ++i) {
    const std::string where = name + ": keys[" + std::to_string(i) + "]";
    FittedKey key = readKey(doc["keys"][i], where);
    if (!keys.empty() && key.frame <= keys.back().frame)
      throw std::runtime_error(where + ": frame " + std::to_string(key.frame) +
                               " does not follow frame " + std::to_string(keys.back().frame));
    keys.push_back(std::move(key));
  }
  return keys;
}

std::vector<FittedKey> readFittedKeys(const std::string& path) {
  return parseFittedKeys(common::readTextFile(path), path);
}

double fittedKeysFps(const std::vector<FittedKey>& keys) {
  for (auto it = keys.rbegin(); it != keys.rend(); ++it)
    if (it->time_s > 0 && it->frame > 0) return it->frame / it->time_s;
  return 0.0;
}

TrackSet fittedTracks(const std::vector<FittedKey>& keys, int shift_frames, Ease ease) {
  TrackSet tracks;
  for (const FittedKey& k : keys) {
    const int frame = k.frame + shift_frames;
    if (frame < 0) continue;
    for (const auto& [name, v] : k.tensions) tracks[name].add({frame, v, ease});
  }
  return tracks;
}

AvOffset estimateAvOffset(const std::vector<double>& video_opening, const std::vector<double>& audio_opening,
                          int max_lag_frames) {
  // The frame-to-frame changes: openings and closings meet the sound's onsets and releases
  // sharply, where levels mislead (a mouth opened for breath in silence, a vowel quieter
  // than its neighbours; on the GRID clips, levels put bbaf2n 4 frames off, changes 0).
  const common::BestLag best = common::bestLag(changes(video_opening), changes(audio_opening), max_lag_frames);
  return {best.lag, best.r};
}

std::vector<double> audioJaw(const std::vector<double>& opening, const AudioJawOptions& o) {
  std::vector<double> jaw(opening.size());
  const double scale = o.jaw_open * o.articulation;
  for (std::size_t f = 0; f < jaw.size(); ++f) {
    // The sound lead_frames later, linearly between frames, held at the ends.
    const double at = std::clamp(double(f) + o.lead_frames, 0.0, double(opening.size() - 1));
    const std::size_t i = std::size_t(at);
    const double t = at - double(i);
    const double v = i + 1 < opening.size() ? (1 - t) * opening[i] + t * opening[i + 1] : opening[i];
    jaw[f] = std::clamp(scale * v, 0.0, 1.0);
  }
  return jaw;
}

}  // namespace phonoscope::speechmap
