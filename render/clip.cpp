// Clips: frames rendered on the caller's thread (two in flight), written on a writer
// thread to the ffmpeg program's standard input as raw RGB (ffmpeg muxes the sound in the
// same run) or to numbered PNG files.
#include "render/render.h"

#include "common/frames.h"
#include "common/subprocess.h"
#include "common/text.h"


#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace fs = std::filesystem;

namespace phonoscope::render {
namespace {

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", x);
  return text;
}

// ffmpeg's atempo takes factors in 0.5..100: slower speeds are chained.
std::string atempoChain(double speed) {
  std::string chain;
  while (speed < 0.5) {
    chain += "atempo=0.5,";
    speed /= 0.5;
  }
  return chain + "atempo=" + number(speed);
}

}  // namespace

bool clipHasSound(const ClipOptions& o) { return !o.audio.empty() && !o.silent && (o.speed == 1.0 || o.slowed_sound); }

std::vector<std::string> h264Arguments() {
  // A fixed encoder thread count and bit-exact muxing: the same frames give the same bytes
  // on any machine (x264 otherwise splits its work by the number of cores).
  return {"-c:v", "libx264", "-preset", "veryfast", "-crf", "18", "-pix_fmt", "yuv420p",
          "-threads", "2", "-fflags", "+bitexact", "-flags:v", "+bitexact"};
}

namespace {

std::vector<std::string> ffmpegArguments(const ClipOptions& o, const std::string& path) {
  const RenderOptions& r = o.render;
  std::vector<std::string> a{"ffmpeg", "-hide_banner", "-loglevel", "error", "-y",
                             "-f", "rawvideo", "-pix_fmt", "rgb24",
                             "-s", std::to_string(r.width) + "x" + std::to_string(r.height),
                             "-framerate", number(o.fps), "-i", "-"};
  bool sound = clipHasSound(o);
  if (sound) a.insert(a.end(), {"-i", o.audio, "-map", "0:v:0", "-map", "1:a:0"});
  const std::vector<std::string> video = h264Arguments();
  a.insert(a.end(), video.begin(), video.end());
  if (sound && o.copy_sound) {
    a.insert(a.end(), {"-c:a", "copy"});
  } else if (sound) {
    a.insert(a.end(), {"-c:a", "aac", "-b:a", "160k", "-flags:a", "+bitexact"});
    if (o.speed != 1.0) a.insert(a.end(), {"-filter:a", atempoChain(o.speed)});
  }
  std::string ext = fs::path(path).extension().string();
  if (ext == ".mp4" || ext == ".mov" || ext == ".m4v") a.insert(a.end(), {"-movflags", "+faststart"});
  a.push_back(path);
  return a;
}

// A frame to write, `repeat` times in a row (slow motion holds frames).
struct Job {
  Image image;
  int repeat = 1;
};

// Writes jobs on its own thread, in order; a bounded queue keeps memory flat.
class FrameWriter {
 public:
  FrameWriter(const ClipOptions& options, const std::string& path)
      : path_(path), caption_(options.caption, options.render.width, options.render.height) {
    if (options.format == ClipFormat::Video) {
      common::ChildOptions child;
      child.pipe_input = true;
      child.install_hint = "Debian's ffmpeg";
      ffmpeg_ = std::make_unique<common::ChildProcess>(ffmpegArguments(options, path), child);
    }
    thread_ = std::thread([this] { loop(); });
  }
  ~FrameWriter() {
    close();
    if (thread_.joinable()) thread_.join();
  }

  void push(Job job) {
    std::unique_lock<std::mutex> lock(mutex_);
    space_.wait(lock, [this] { return queue_.size() < 3 || failure_; });
    rethrowLocked();
    queue_.push_back(std::move(job));
    ready_.notify_one();
  }

  // Waits for every frame to be written, then for ffmpeg; throws on any failure.
  void finish() {
    close();
    thread_.join();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      rethrowLocked();
    }
    if (ffmpeg_) {
      int status = ffmpeg_->wait();
      if (status != 0) throw std::runtime_error(path_ + ": ffmpeg failed: " + ffmpegMessage());
    }
  }

 private:
  void close() {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
    ready_.notify_one();
  }

  void rethrowLocked() {
    if (failure_) std::rethrow_exception(failure_);
  }

  // ffmpeg's message, without the "path: " it starts with when it names our file.
  std::string ffmpegMessage() const {
    const std::string line = ffmpeg_->lastErrorLine();
    return line.empty() ? "no message" : common::withoutPath(line, path_);
  }

  void loop() {
    try {
      for (;;) {
        Job job;
        {
          std::unique_lock<std::mutex> lock(mutex_);
          ready_.wait(lock, [this] { return !queue_.empty() || closed_; });
          if (queue_.empty()) return;
          job = std::move(queue_.front());
          queue_.pop_front();
          space_.notify_one();
        }
        caption_.draw(job.image);
        for (int k = 0; k < job.repeat; ++k) write(job.image, k > 0);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      failure_ = std::current_exception();
      space_.notify_all();
    }
  }

  void write(const Image& image, bool again) {
    if (ffmpeg_) {
      if (!ffmpeg_->write(image.rgb.data(), image.rgb.size())) {
        ffmpeg_->wait();
        throw std::runtime_error(path_ + ": ffmpeg stopped: " + ffmpegMessage());
      }
    } else {
      char name[32];
      std::snprintf(name, sizeof name, "%06d.png", written_);
      fs::path file = fs::path(path_) / name;
      if (again)
        fs::copy_file(lastFile_, file);
      else
        image::writePng(image, file.string());
      lastFile_ = file;
    }
    ++written_;
  }

  std::string path_;
  const image::Caption caption_;
  std::unique_ptr<common::ChildProcess> ffmpeg_;
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable ready_, space_;
  std::deque<Job> queue_;
  bool closed_ = false;
  std::exception_ptr failure_;
  int written_ = 0;
  fs::path lastFile_;
};

bool sameMesh(const face::TriangleMesh& a, const face::TriangleMesh& b) {
  return a.positions == b.positions && a.normals == b.normals && a.materials == b.materials &&
         a.triangles == b.triangles;
}

// Output frame j shows source frame floor(j * speed): held 1/speed times at speed < 1.
int sourceOf(int outputFrame, double speed) { return int(std::floor(outputFrame * speed + 1e-9)); }

}  // namespace

ClipFormat clipFormatFor(const std::string& path) {
  return !path.empty() && path.back() == '/' ? ClipFormat::PngFrames : ClipFormat::Video;
}

ClipFrames clipFrames(const ClipOptions& o) {
  if (!(o.fps > 0 && o.fps <= 1000)) throw std::runtime_error("frame rate must be in (0, 1000] fps");
  if (!(o.speed >= 0.05 && o.speed <= 20)) throw std::runtime_error("speed must be in 0.05..20");
  validate(o.render);
  if (o.format == ClipFormat::Video && (o.render.width % 2 || o.render.height % 2))
    throw std::runtime_error("video needs an even width and height (H.264 4:2:0)");
  common::requireFrameLimit(o.frame_count, "the clip");
  common::requireFrameLimit(std::ceil(o.frame_count / o.speed - 1e-9), "the clip at speed " + number(o.speed));
  ClipFrames f;
  f.source = o.frame_count;
  f.output = int(std::ceil(o.frame_count / o.speed - 1e-9));
  if (f.source < 1 || f.output < 1) throw std::runtime_error("the clip has no frames");
  return f;
}

namespace {

void requireFrameFolder(const ClipOptions& options, const std::string& path) {
  if (options.format == ClipFormat::PngFrames && !fs::is_directory(path))
    throw std::runtime_error(path + ": folder for the frames does not exist");
}

// Calls run(source frame, output frames showing it) for the clip's runs of output frames
// that show the same source frame, in order (the source's last frame held past its end).
template <class Run>
void forEachRun(const ClipOptions& options, const ClipFrames& frames, Run run) {
  const int lastSource = frames.source - 1;
  for (int j = 0; j < frames.output;) {
    const int s = sourceOf(j, options.speed);
    int end = j + 1;
    while (end < frames.output && sourceOf(end, options.speed) == s) ++end;
    run(std::min(s, lastSource), end - j);
    j = end;
  }
}

}  // namespace

void writeClip(const FrameSource& source, const ClipOptions& options, const std::string& path) {
  ClipFrames frames = clipFrames(options);
  requireFrameFolder(options, path);
  Renderer renderer(options.render);
  FrameWriter writer(options, path);
  std::deque<int> repeats;  // output frames per submitted render, in order
  int done = 0;
  auto collectOne = [&] {
    Job job{renderer.collect(), repeats.front()};
    repeats.pop_front();
    done += job.repeat;
    writer.push(std::move(job));
    if (options.progress) options.progress(double(done) / frames.output);
  };
  face::TriangleMesh previous;
  forEachRun(options, frames, [&](int frame, int repeat) {
    face::TriangleMesh mesh = source(frame);
    // A held pose (the same mesh again) is drawn once: the frame in flight is repeated.
    if (!repeats.empty() && sameMesh(mesh, previous)) {
      repeats.back() += repeat;
      return;
    }
    if (renderer.pending() == renderer.capacity()) collectOne();
    renderer.submit(mesh);
    repeats.push_back(repeat);
    previous = std::move(mesh);
  });
  while (renderer.pending() > 0) collectOne();
  writer.finish();
}

void writeImageClip(const ImageSource& source, const ClipOptions& options, const std::string& path) {
  ClipFrames frames = clipFrames(options);
  requireFrameFolder(options, path);
  FrameWriter writer(options, path);
  int done = 0;
  forEachRun(options, frames, [&](int frame, int repeat) {
    Image image = source(frame);
    if (image.width != options.render.width || image.height != options.render.height)
      throw std::runtime_error(path + ": frame " + std::to_string(frame) + " is " + std::to_string(image.width) +
                               "x" + std::to_string(image.height) + ", the clip " +
                               std::to_string(options.render.width) + "x" + std::to_string(options.render.height));
    writer.push({std::move(image), repeat});
    done += repeat;
    if (options.progress) options.progress(double(done) / frames.output);
  });
  writer.finish();
}

}  // namespace phonoscope::render
