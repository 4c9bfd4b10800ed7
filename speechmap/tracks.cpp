#include "speechmap/tracks.h"

#include "common/frames.h"
#include "common/text.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phonoscope::speechmap {

using nlohmann::json;

namespace {

class Reader {
 public:
  explicit Reader(const std::string& name) : name_(name) {}

  [[noreturn]] void fail(const std::string& problem) const { throw std::runtime_error(name_ + ": " + problem); }

  double tension(const json& v, const std::string& parameter, std::size_t frame) const {
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      fail("track '" + parameter + "' frame " + std::to_string(frame) + ": not a finite number");
    const double t = v.get<double>();
    if (!(t >= 0 && t <= 1))
      fail("track '" + parameter + "' frame " + std::to_string(frame) + ": tension outside 0..1");
    return t;
  }

  // Labels go into TSV and CSV cells: printable, no tabs or line breaks.
  std::string label(const json& v) const {
    if (!v.is_string()) fail("'visemes' holds a value that is not a string");
    const std::string text = v.get<std::string>();
    common::requireUtf8(text, name_ + ": viseme label");
    for (unsigned char c : text)
      if (c < 0x20 || c == 0x7f) fail("viseme label '" + text + "' holds a control character");
    return text;
  }

  void frameCount(std::size_t n) const { common::requireFrameLimit(double(n), name_); }

  void tracksShape(const json& doc, FrameTracks& out) const {
    if (!doc["tracks"].is_object()) fail("'tracks' must be an object");
    long long count = -1;
    if (doc.contains("frame_count")) {
      if (!doc["frame_count"].is_number_integer() || doc["frame_count"].get<long long>() < 0)
        fail("'frame_count' must be a whole number >= 0");
      count = doc["frame_count"].get<long long>();
      frameCount(std::size_t(count));
    }
    for (const auto& [parameter, values] : doc["tracks"].items()) {
      if (!values.is_array()) fail("track '" + parameter + "' is not an array");
      if (count < 0) count = static_cast<long long>(values.size());
      if (static_cast<long long>(values.size()) != count)
        fail("track '" + parameter + "' must hold frame_count (" + std::to_string(count) + ") values");
      std::vector<double>& track = out.tracks[parameter];
      for (std::size_t i = 0; i < values.size(); ++i) track.push_back(tension(values[i], parameter, i));
    }
    out.frame_count = int(std::max(0LL, count));
  }

  // One object per frame; a parameter absent from a frame is at rest there.
  void framesShape(const json& doc, FrameTracks& out) const {
    const json& frames = doc["frames"];
    if (!frames.is_array()) fail("'frames' must be an array");
    frameCount(frames.size());
    out.frame_count = int(frames.size());
    bool hinted = false;
    for (std::size_t f = 0; f < frames.size(); ++f) {
      if (!frames[f].is_object()) fail("frame " + std::to_string(f) + " is not an object");
      for (const auto& [parameter, value] : frames[f].items()) {
        if (parameter == "viseme") {
          hinted = true;
          continue;
        }
        std::vector<double>& track = out.tracks[parameter];
        track.resize(frames.size(), 0.0);
        track[f] = tension(value, parameter, f);
      }
    }
    if (hinted && doc.contains("visemes")) fail("both 'visemes' and per-frame 'viseme' given");
    if (hinted)
      for (const json& frame : frames) out.visemes.push_back(frame.contains("viseme") ? label(frame["viseme"]) : "");
  }

  void keyFrames(const json& doc, FrameTracks& out) const {
    if (!doc.contains("key_frames")) return;
    const json& k = doc["key_frames"];
    if (!k.is_array()) fail("'key_frames' must be an array of frame numbers");
    for (const json& f : k) {
      if (!f.is_number_integer() || f.get<long long>() < 0 || f.get<long long>() >= out.frame_count)
        fail("'key_frames' holds a value that is not a frame of the tracks");
      out.key_frames.push_back(f.get<int>());
    }
  }

  void visemes(const json& doc, FrameTracks& out) const {
    if (!doc.contains("visemes")) return;
    const json& v = doc["visemes"];
    if (!v.is_array() || v.size() != std::size_t(out.frame_count))
      fail("'visemes' must hold frame_count (" + std::to_string(out.frame_count) + ") labels");
    for (const json& l : v) out.visemes.push_back(label(l));
  }

 private:
  std::string name_;
};

}  // namespace

FrameTracks sampleTracks(const TrackSet& tracks, double fps, int frame_count, const std::string& method) {
  FrameTracks out;
  out.fps = fps, out.frame_count = frame_count, out.method = method;
  for (const auto& [name, track] : tracks) {
    std::vector<double>& values = out.tracks[name];
    values.resize(frame_count > 0 ? frame_count : 0);
    for (int f = 0; f < frame_count; ++f) values[f] = track.evaluate(f);
  }
  return out;
}

face::Pose snapshot(const FrameTracks& tracks, int frame) {
  face::Pose pose;
  if (tracks.frame_count <= 0) return pose;
  const int f = std::clamp(frame, 0, tracks.frame_count - 1);
  for (const auto& [name, values] : tracks.tracks) pose[name] = values[f];
  return pose;
}

face::Pose poseAt(const FrameTracks& tracks, double time_s) {
  face::Pose pose;
  if (tracks.frame_count <= 0) return pose;
  const int last = tracks.frame_count - 1;
  const double x = std::clamp(time_s * tracks.fps, 0.0, double(last));
  const int i = std::min(int(std::floor(x)), last), j = std::min(i + 1, last);
  const double t = x - i;
  for (const auto& [name, values] : tracks.tracks) pose[name] = values[i] + t * (values[j] - values[i]);
  return pose;
}

FrameTracks resample(const FrameTracks& input, double fps) {
  FrameTracks out = input;
  out.fps = fps;
  out.frame_count = std::max(1, common::frameCount(input.duration_s(), fps));
  out.visemes.clear();
  out.key_frames.clear();
  for (int k : input.key_frames) {
    const int f = std::min(out.frame_count - 1, int(std::lround(k / input.fps * fps)));
    if (out.key_frames.empty() || out.key_frames.back() != f) out.key_frames.push_back(f);
  }
  for (auto& [name, values] : out.tracks) values.assign(out.frame_count, 0.0);
  for (int f = 0; f < out.frame_count; ++f)
    for (const auto& [name, tension] : poseAt(input, f / fps)) out.tracks[name][f] = tension;
  if (!input.visemes.empty() && input.frame_count > 0)
    for (int f = 0; f < out.frame_count; ++f)
      out.visemes.push_back(input.visemes[std::min(common::frameAt(f / fps, input.fps), input.frame_count - 1)]);
  return out;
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
  if (!tracks.key_frames.empty()) doc["key_frames"] = tracks.key_frames;
  if (!tracks.sound_file.empty()) doc["sound_file"] = tracks.sound_file;
  return doc.dump() + "\n";
}

FrameTracks parseFrameTracks(const std::string& text, const std::string& name) {
  const Reader reader(name);
  const json doc = json::parse(text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) reader.fail("not a JSON tracks file");
  FrameTracks out;
  if (!doc.contains("fps") || !doc["fps"].is_number() || !(doc["fps"].get<double>() > 0) ||
      !std::isfinite(doc["fps"].get<double>()))
    reader.fail("'fps' must be a positive number");
  out.fps = doc["fps"].get<double>();
  if (doc.contains("method")) {
    if (!doc["method"].is_string()) reader.fail("'method' must be a string");
    out.method = doc["method"].get<std::string>();
  }
  if (doc.contains("tracks"))
    reader.tracksShape(doc, out);
  else if (doc.contains("frames"))
    reader.framesShape(doc, out);
  else
    reader.fail("neither 'tracks' nor 'frames' found (not a tracks file)");
  if (out.visemes.empty()) reader.visemes(doc, out);
  reader.keyFrames(doc, out);
  if (doc.contains("sound_file")) {
    if (!doc["sound_file"].is_string()) reader.fail("'sound_file' must be a string");
    out.sound_file = doc["sound_file"].get<std::string>();
  }
  return out;
}

FrameTracks readFrameTracks(const std::string& path) {
  return parseFrameTracks(common::readTextFile(path, "tracks file"), path);
}

std::vector<std::string> parameterOrder(const FrameTracks& tracks) {
  std::vector<std::string> order;
  for (const std::string& name : face::mouthParameters())
    if (tracks.tracks.count(name)) order.push_back(name);
  for (const auto& [name, values] : tracks.tracks)
    if (std::find(order.begin(), order.end(), name) == order.end()) order.push_back(name);
  return order;
}

}  // namespace phonoscope::speechmap
