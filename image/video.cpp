#include "image/video.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <future>
#include <map>
#include <mutex>
#include <stdexcept>

namespace phonoscope::image {
namespace {

// "25/1" or "30000/1001" as a number; 0 when it is not one.
double rational(const std::string& text) {
  const std::size_t slash = text.find('/');
  const double num = std::strtod(text.c_str(), nullptr);
  const double den = slash == std::string::npos ? 1.0 : std::strtod(text.c_str() + slash + 1, nullptr);
  return den > 0 && std::isfinite(num / den) ? num / den : 0.0;
}

// ffmpeg's message for `path`, without the "path: " it starts with.
std::string problem(const std::string& message, const std::string& path) {
  const std::string line = message.substr(0, message.find('\n'));
  return line.rfind(path + ": ", 0) == 0 ? line.substr(path.size() + 2) : line;
}

std::string filters(const VideoInfo& info, const VideoFormat& f, int& width, int& height) {
  std::string chain;
  width = info.width, height = info.height;
  if (f.crop) {
    const int x = std::clamp(f.crop->x, 0, info.width - 1), y = std::clamp(f.crop->y, 0, info.height - 1);
    const int w = std::clamp(f.crop->width, 1, info.width - x), h = std::clamp(f.crop->height, 1, info.height - y);
    chain = "crop=" + std::to_string(w) + ":" + std::to_string(h) + ":" + std::to_string(x) + ":" + std::to_string(y);
    width = w, height = h;
  }
  if (f.width > 0 && f.height > 0 && (f.width != width || f.height != height)) {
    chain += (chain.empty() ? "" : ",") + std::string("scale=") + std::to_string(f.width) + ":" +
             std::to_string(f.height) + ":flags=bicubic";
    width = f.width, height = f.height;
  }
  return chain;
}

VideoInfo runProbe(const std::string& path) {
  const common::ProgramResult probe =
      common::runProgram({"ffprobe", "-v", "error", "-select_streams", "v:0", "-show_entries",
                          "stream=width,height,avg_frame_rate,r_frame_rate,nb_frames", "-of", "json", path},
                         "Debian's ffmpeg");
  if (probe.status != 0) throw std::runtime_error(path + ": not a video ffmpeg reads (" + problem(probe.err, path) + ")");
  const nlohmann::json doc = nlohmann::json::parse(probe.out, nullptr, false);
  if (doc.is_discarded() || !doc.contains("streams") || doc["streams"].empty())
    throw std::runtime_error(path + ": has no video stream");
  const nlohmann::json& s = doc["streams"][0];
  VideoInfo info;
  info.width = s.value("width", 0), info.height = s.value("height", 0);
  info.fps = rational(s.value("avg_frame_rate", std::string()));
  if (!(info.fps > 0)) info.fps = rational(s.value("r_frame_rate", std::string()));
  info.frame_count = std::atoi(s.value("nb_frames", std::string("0")).c_str());
  if (!(info.fps > 0 && info.fps <= 1000)) throw std::runtime_error(path + ": the video has no frame rate");
  if (info.width < 1 || info.height < 1 || info.width > kMaxSide || info.height > kMaxSide)
    throw std::runtime_error(path + ": the video has no usable frame size");
  return info;
}

void requireFile(const std::string& path) {
  if (!std::filesystem::exists(path)) throw std::runtime_error(path + ": video not found");
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error(path + ": video is not a file");
}

// One ffprobe per file and version of it: the trace stage asks for the same video's
// properties from two threads (the frames and the sound's accents), and each ffprobe
// costs about 0.2 s of start-up. A file changed since (size or mtime) is probed again.
VideoInfo probeOnce(const std::string& path) {
  namespace fs = std::filesystem;
  const std::string key = path + '\n' + std::to_string(fs::file_size(path)) + ' ' +
                          std::to_string(fs::last_write_time(path).time_since_epoch().count());
  static std::mutex mutex;
  static std::map<std::string, std::shared_future<VideoInfo>> probed;
  std::promise<VideoInfo> mine;
  std::shared_future<VideoInfo> result;
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto [it, fresh] = probed.try_emplace(key, mine.get_future().share());
    result = it->second;
    if (!fresh) return result.get();
  }
  try {
    mine.set_value(runProbe(path));
  } catch (...) {
    mine.set_exception(std::current_exception());
    std::lock_guard<std::mutex> lock(mutex);
    probed.erase(key);  // a failure is not remembered: the next call says it again
  }
  return result.get();
}

}  // namespace

VideoInfo probeVideo(const std::string& path) {
  requireFile(path);
  return probeOnce(path);
}

// ffmpeg starts before the probe is read when its filters do not depend on the frame
// size (no crop, no scaling): the two programs' start-ups, about 0.2 s each, then overlap.
VideoReader::VideoReader(const std::string& path, const VideoFormat& format, VideoProber probe) : path_(path) {
  channels_ = format.grey ? 1 : 3;
  const bool sized_filters = format.crop || (format.width > 0 && format.height > 0);
  requireFile(path);
  if (sized_filters) info_ = probe(path);
  const std::string chain = filters(info_, format, width_, height_);
  std::vector<std::string> argv{"ffmpeg", "-nostdin", "-v", "error", "-i", path, "-map", "0:v:0"};
  if (!chain.empty()) argv.insert(argv.end(), {"-vf", chain});
  argv.insert(argv.end(), {"-f", "rawvideo", "-pix_fmt", format.grey ? "gray" : "rgb24", "-"});
  common::ChildOptions options;
  options.pipe_output = true;
  options.install_hint = "Debian's ffmpeg";
  ffmpeg_ = std::make_unique<common::ChildProcess>(argv, options);
  if (!sized_filters) {
    info_ = probe(path);
    width_ = info_.width, height_ = info_.height;
  }
}

bool VideoReader::next(std::vector<std::uint8_t>& pixels) {
  pixels.resize(std::size_t(width_) * height_ * channels_);
  std::size_t got = 0;
  while (got < pixels.size()) {
    const std::size_t n = ffmpeg_->read(pixels.data() + got, pixels.size() - got);
    if (n == 0) break;
    got += n;
  }
  if (got == pixels.size()) return true;
  if (ffmpeg_->wait() != 0 && got == 0 && ffmpeg_->lastErrorLine().size())
    throw std::runtime_error(path_ + ": cannot decode (" + problem(ffmpeg_->lastErrorLine(), path_) + ")");
  return false;
}

bool VideoReader::next(Image& frame) {
  if (channels_ != 3) throw std::logic_error("VideoReader: an RGB frame from a grey reader");
  if (frame.width != width_ || frame.height != height_) frame = Image(width_, height_);
  return next(frame.rgb);
}

}  // namespace phonoscope::image
