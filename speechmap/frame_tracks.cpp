#include "speechmap/speechmap.h"

#include "speechmap/text_io.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phonoscope::speechmap {

using nlohmann::json;

int frameCount(double duration_s, double fps) {
  if (!(duration_s > 0) || !(fps > 0)) return 0;
  return int(std::ceil(duration_s * fps - 1e-6));
}

FrameTracks sampleTracks(const TrackSet& tracks, double fps, int frame_count,
                         const std::string& method) {
  FrameTracks out{fps, frame_count, method, {}, {}};
  for (const auto& [name, track] : tracks) {
    std::vector<double>& values = out.tracks[name];
    values.resize(frame_count > 0 ? frame_count : 0);
    for (int f = 0; f < frame_count; ++f) values[f] = track.evaluate(f);
  }
  return out;
}

std::map<std::string, double> snapshot(const FrameTracks& tracks, int frame) {
  std::map<std::string, double> tensions;
  if (tracks.frame_count <= 0) return tensions;
  const int f = std::clamp(frame, 0, tracks.frame_count - 1);
  for (const auto& [name, values] : tracks.tracks) tensions[name] = values[f];
  return tensions;
}

std::string formatFrameTracks(const FrameTracks& tracks) {
  json tracksJson = json::object();
  for (const auto& [name, values] : tracks.tracks) {
    json array = json::array();
    for (double v : values) array.push_back(std::round(v * 1e6) / 1e6);
    tracksJson[name] = std::move(array);
  }
  json doc = {{"fps", tracks.fps},
              {"frame_count", tracks.frame_count},
              {"method", tracks.method},
              {"tracks", std::move(tracksJson)}};
  if (!tracks.visemes.empty()) doc["visemes"] = tracks.visemes;
  return doc.dump() + "\n";
}

FrameTracks parseFrameTracks(const std::string& text, const std::string& name) {
  json doc = json::parse(text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object())
    throw std::runtime_error(name + ": not a JSON tracks file");
  auto fail = [&](const std::string& problem) { throw std::runtime_error(name + ": " + problem); };
  FrameTracks out;
  if (!doc.contains("fps") || !doc["fps"].is_number() || !(doc["fps"].get<double>() > 0))
    fail("'fps' must be a positive number");
  out.fps = doc["fps"].get<double>();
  if (!doc.contains("frame_count") || !doc["frame_count"].is_number_integer() ||
      doc["frame_count"].get<long long>() < 0 || doc["frame_count"].get<long long>() > 1e8)
    fail("'frame_count' must be a whole number >= 0");
  out.frame_count = doc["frame_count"].get<int>();
  if (!doc.contains("method") || !doc["method"].is_string()) fail("'method' must be a string");
  out.method = doc["method"].get<std::string>();
  if (!doc.contains("tracks") || !doc["tracks"].is_object()) fail("'tracks' must be an object");
  for (const auto& [parameter, values] : doc["tracks"].items()) {
    if (!values.is_array() || values.size() != std::size_t(out.frame_count))
      fail("track '" + parameter + "' must hold frame_count (" +
           std::to_string(out.frame_count) + ") values");
    std::vector<double>& track = out.tracks[parameter];
    for (const json& v : values) {
      if (!v.is_number() || !std::isfinite(v.get<double>()))
        fail("track '" + parameter + "' holds a value that is not a finite number");
      track.push_back(v.get<double>());
    }
  }
  if (doc.contains("visemes")) {
    const json& v = doc["visemes"];
    if (!v.is_array() || v.size() != std::size_t(out.frame_count))
      fail("'visemes' must hold frame_count (" + std::to_string(out.frame_count) + ") class names");
    for (const json& label : v) {
      if (!label.is_string()) fail("'visemes' holds a value that is not a string");
      out.visemes.push_back(label.get<std::string>());
    }
  }
  return out;
}

FrameTracks readFrameTracks(const std::string& path) {
  return parseFrameTracks(detail::readTextFile(path), path);
}

void writeFrameTracks(const std::string& path, const FrameTracks& tracks) {
  detail::writeTextFileAtomically(path, formatFrameTracks(tracks));
}

}  // namespace phonoscope::speechmap
