// Tension tracks for rendering, in either JSON shape (per-frame objects, or the speech
// map's per-parameter arrays).
#include "render/render.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace phonoscope::render {

using nlohmann::json;

PoseFrames parsePoseFrames(const std::string& text, const std::string& source) {
  auto fail = [&](const std::string& problem) { throw std::runtime_error(source + ": " + problem); };
  json doc = json::parse(text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) fail("not a JSON tracks file");
  PoseFrames out;
  if (!doc.contains("fps") || !doc["fps"].is_number() || !(doc["fps"].get<double>() > 0) ||
      !std::isfinite(doc["fps"].get<double>()))
    fail("'fps' must be a positive number");
  out.fps = doc["fps"].get<double>();
  auto value = [&](const json& v, const std::string& name, std::size_t frame) {
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      fail("frame " + std::to_string(frame) + ": '" + name + "' is not a finite number");
    return v.get<double>();
  };
  if (doc.contains("frames")) {
    if (!doc["frames"].is_array()) fail("'frames' must be an array");
    for (const json& frame : doc["frames"]) {
      if (!frame.is_object()) fail("frame " + std::to_string(out.frames.size()) + " is not an object");
      face::Pose pose;
      for (const auto& [name, v] : frame.items()) pose[name] = value(v, name, out.frames.size());
      out.frames.push_back(std::move(pose));
    }
  } else if (doc.contains("tracks")) {
    if (!doc["tracks"].is_object()) fail("'tracks' must be an object");
    long long count = -1;
    if (doc.contains("frame_count")) {
      if (!doc["frame_count"].is_number_integer() || doc["frame_count"].get<long long>() < 0)
        fail("'frame_count' must be a whole number >= 0");
      count = doc["frame_count"].get<long long>();
    }
    for (const auto& [name, values] : doc["tracks"].items()) {
      if (!values.is_array()) fail("track '" + name + "' is not an array");
      if (count < 0) count = static_cast<long long>(values.size());
      if (static_cast<long long>(values.size()) != count)
        fail("track '" + name + "' holds " + std::to_string(values.size()) + " values, not " +
             std::to_string(count));
    }
    out.frames.resize(count < 0 ? 0 : std::size_t(count));
    for (const auto& [name, values] : doc["tracks"].items())
      for (std::size_t i = 0; i < values.size(); ++i) out.frames[i][name] = value(values[i], name, i);
  } else {
    fail("neither 'frames' nor 'tracks' found");
  }
  if (out.frames.empty()) fail("no frames");
  return out;
}

PoseFrames readPoseFrames(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": tracks file cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return parsePoseFrames(text.str(), path);
}

face::Pose poseAt(const PoseFrames& tracks, double time_s) {
  double x = time_s * tracks.fps;
  int last = int(tracks.frames.size()) - 1;
  if (!(x > 0)) return tracks.frames.front();
  if (x >= last) return tracks.frames.back();
  int i = int(std::floor(x));
  double t = x - i;
  face::Pose pose = tracks.frames[i];
  for (auto& [name, v] : pose) v *= 1 - t;
  for (const auto& [name, v] : tracks.frames[i + 1]) pose[name] += t * v;
  return pose;
}

}  // namespace phonoscope::render
