// Test helpers: shell commands, ffprobe of a clip's streams, a generated sine WAV.
#pragma once

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <string>

namespace phonoscope::render::test {

// Runs a shell command; its standard output, and its exit status in `status`.
inline std::string shell(const std::string& command, int* status = nullptr) {
  std::string out;
  std::FILE* p = popen(command.c_str(), "r");
  if (!p) return out;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, p)) > 0;) out.append(buffer, n);
  int s = pclose(p);
  if (status) *status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  return out;
}

inline std::string shellQuoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// A path in the test temporary folder, with a prefix of this suite's own.
inline std::string tempPath(const std::string& name) {
  return (std::filesystem::path(::testing::TempDir()) / ("phonoscope_render_" + name)).string();
}

struct StreamInfo {
  bool present = false;
  std::string codec;
  int width = 0, height = 0, frames = 0;
  std::string frame_rate;  // e.g. "25/1"
  double duration_s = 0;
};

// The first video and audio streams of `path`, frames counted by decoding.
inline void probe(const std::string& path, StreamInfo& video, StreamInfo& audio) {
  std::string out = shell("ffprobe -v error -count_frames -show_entries "
                          "stream=codec_type,codec_name,width,height,r_frame_rate,nb_read_frames,duration "
                          "-of json " + shellQuoted(path));
  nlohmann::json doc = nlohmann::json::parse(out, nullptr, false);
  video = audio = StreamInfo{};
  if (doc.is_discarded() || !doc.contains("streams")) return;
  for (const auto& s : doc["streams"]) {
    StreamInfo& info = s.value("codec_type", "") == "video" ? video : audio;
    if (info.present) continue;
    info.present = true;
    info.codec = s.value("codec_name", "");
    info.width = s.value("width", 0);
    info.height = s.value("height", 0);
    info.frame_rate = s.value("r_frame_rate", "");
    info.frames = std::stoi(s.value("nb_read_frames", "0"));
    info.duration_s = std::stod(s.value("duration", "0"));
  }
}

// A mono sine tone of `duration_s` seconds written as WAV with ffmpeg's lavfi source.
inline std::string sineWav(const std::string& name, double duration_s, int rate_hz = 16000) {
  std::string path = tempPath(name);
  shell("ffmpeg -nostdin -v error -y -f lavfi -i sine=frequency=220:sample_rate=" + std::to_string(rate_hz) +
        ":duration=" + std::to_string(duration_s) + " " + shellQuoted(path));
  return path;
}

}  // namespace phonoscope::render::test
