// The exporters' common input: tracks files in the speech map's or the renderer's JSON
// shape, resampling to another frame rate, and the registry of formats.
#include "app/exporter.h"

#include "face/pose.h"
#include "speechmap/speechmap.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace phonoscope::app {

using nlohmann::json;

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& problem) {
  throw std::runtime_error(source + ": " + problem);
}

// The mouth parameters in their documented order, then any others by name.
std::vector<std::string> exportOrder(const std::map<std::string, std::vector<double>>& tracks) {
  std::vector<std::string> order;
  for (const std::string& name : face::mouthParameters())
    if (tracks.count(name)) order.push_back(name);
  for (const auto& [name, values] : tracks)
    if (std::find(order.begin(), order.end(), name) == order.end()) order.push_back(name);
  return order;
}

// Labels go into TSV and CSV cells: printable, no tabs or line breaks.
void checkLabel(const std::string& label, const std::string& source) {
  for (unsigned char c : label)
    if (c < 0x20 || c == 0x7f) fail(source, "viseme label '" + label + "' holds a control character");
}

std::vector<std::string> readVisemes(const json& doc, int frame_count, const std::string& source) {
  std::vector<std::string> visemes;
  if (!doc.contains("visemes")) return visemes;
  const json& v = doc["visemes"];
  if (!v.is_array() || v.size() != std::size_t(frame_count))
    fail(source, "'visemes' must be an array of " + std::to_string(frame_count) + " labels");
  for (const json& label : v) {
    if (!label.is_string()) fail(source, "'visemes' holds a value that is not a string");
    checkLabel(label.get<std::string>(), source);
    visemes.push_back(label.get<std::string>());
  }
  return visemes;
}

// The renderer's shape: one object per frame; a parameter absent from a frame is at rest.
void readFrames(const json& doc, ExportInput& in) {
  const json& frames = doc["frames"];
  if (!frames.is_array()) fail(in.source, "'frames' must be an array");
  in.frame_count = int(frames.size());
  bool hinted = false;
  for (int f = 0; f < in.frame_count; ++f) {
    const json& frame = frames[f];
    std::string where = "frame " + std::to_string(f);
    if (!frame.is_object()) fail(in.source, where + " is not an object");
    for (const auto& [name, value] : frame.items()) {
      if (name == "viseme") {
        if (!value.is_string()) fail(in.source, where + ": 'viseme' must be a string");
        checkLabel(value.get<std::string>(), in.source);
        hinted = true;
        continue;
      }
      if (!value.is_number() || !std::isfinite(value.get<double>()))
        fail(in.source, where + ": '" + name + "' is not a finite number");
      std::vector<double>& track = in.tracks[name];
      track.resize(in.frame_count, 0.0);
      track[f] = value.get<double>();
    }
  }
  if (hinted)
    for (const json& frame : frames) in.visemes.push_back(frame.value("viseme", std::string()));
  if (!doc.contains("visemes")) return;
  if (hinted) fail(in.source, "both 'visemes' and per-frame 'viseme' given");
  in.visemes = readVisemes(doc, in.frame_count, in.source);
}

std::map<std::string, std::unique_ptr<Exporter>>& registry() {
  static std::map<std::string, std::unique_ptr<Exporter>> all;
  return all;
}

}  // namespace

std::map<std::string, double> ExportInput::pose(int frame) const {
  std::map<std::string, double> p;
  for (const auto& [name, values] : tracks) p[name] = values[frame];
  return p;
}

ExportInput parseExportInput(const std::string& text, const std::string& source) {
  json doc = json::parse(text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) fail(source, "not a JSON tracks file");
  ExportInput in;
  in.source = source;
  if (doc.contains("tracks")) {
    speechmap::FrameTracks ft = speechmap::parseFrameTracks(text, source);
    in.fps = ft.fps;
    in.frame_count = ft.frame_count;
    in.method = ft.method;
    in.tracks = std::move(ft.tracks);
    in.visemes = readVisemes(doc, in.frame_count, source);
  } else if (doc.contains("frames")) {
    if (!doc.contains("fps") || !doc["fps"].is_number() || !(doc["fps"].get<double>() > 0) ||
        !std::isfinite(doc["fps"].get<double>()))
      fail(source, "'fps' must be a positive number");
    in.fps = doc["fps"].get<double>();
    if (doc.contains("method") && doc["method"].is_string()) in.method = doc["method"];
    readFrames(doc, in);
  } else {
    fail(source, "neither 'tracks' nor 'frames' found (not a tracks file)");
  }
  if (in.frame_count == 0) fail(source, "no frames to export");
  if (in.tracks.empty()) fail(source, "no tension tracks");
  for (auto& [name, values] : in.tracks)
    for (int f = 0; f < in.frame_count; ++f)
      if (!(values[f] >= 0 && values[f] <= 1))
        fail(source, "track '" + name + "' frame " + std::to_string(f) +
                         ": tension outside 0..1");
  in.parameters = exportOrder(in.tracks);
  return in;
}

ExportInput readExportInput(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) fail(path, "tracks file cannot be read");
  std::ostringstream text;
  text << file.rdbuf();
  return parseExportInput(text.str(), path);
}

ExportInput resample(const ExportInput& input, double fps) {
  ExportInput out = input;
  out.fps = fps;
  out.frame_count = std::max(1, speechmap::frameCount(input.duration_s(), fps));
  const int last = input.frame_count - 1;
  for (auto& [name, values] : out.tracks) {
    const std::vector<double>& source = input.tracks.at(name);
    values.assign(out.frame_count, 0.0);
    for (int f = 0; f < out.frame_count; ++f) {
      double x = std::min<double>(f * input.fps / fps, last);
      int i = std::min(int(std::floor(x)), last);
      int j = std::min(i + 1, last);
      values[f] = source[i] + (x - i) * (source[j] - source[i]);
    }
  }
  if (!input.visemes.empty()) {
    out.visemes.assign(out.frame_count, "");
    for (int f = 0; f < out.frame_count; ++f)
      out.visemes[f] = input.visemes[std::min(int(std::floor(f * input.fps / fps + 1e-9)), last)];
  }
  return out;
}

const std::map<std::string, std::unique_ptr<Exporter>>& exporters() { return registry(); }

bool registerExporter(std::unique_ptr<Exporter> exporter) {
  std::string name = exporter->name();
  registry()[name] = std::move(exporter);
  return true;
}

const Exporter& findExporter(const std::string& name) {
  auto it = registry().find(name);
  if (it != registry().end()) return *it->second;
  std::string known;
  for (const auto& [n, e] : registry()) known += (known.empty() ? "" : ", ") + n;
  throw std::runtime_error("unknown export format '" + name + "' (formats: " + known + ")");
}

std::string formatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6f", std::round(value * 1e6) / 1e6);
  std::string s = text;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string trackTable(const ExportInput& input, char separator) {
  auto cell = [&](const std::string& text) {
    if (separator != ',' || text.find_first_of(",\"") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
  };
  std::string out = "frame" + std::string(1, separator) + "time_s";
  for (const std::string& name : input.parameters) out += separator + cell(name);
  if (!input.visemes.empty()) out += separator + std::string("viseme");
  out += "\n";
  for (int f = 0; f < input.frame_count; ++f) {
    out += std::to_string(f) + separator + formatNumber(f / input.fps);
    for (const std::string& name : input.parameters)
      out += separator + formatNumber(input.tracks.at(name)[f]);
    if (!input.visemes.empty()) out += separator + cell(input.visemes[f]);
    out += "\n";
  }
  return out;
}

}  // namespace phonoscope::app
