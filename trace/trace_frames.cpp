// Traces as the rest of the program uses them: frames without a face, the keys of chosen
// frames, inner openings; and the tracing itself, done in the tracker's module
// (trace/module/), loaded on first use.
#include "trace/trace.h"

#include "common/module.h"
#include "image/video.h"
#include "trace/detail/tracker_module.h"

#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace phonoscope::trace {
namespace {

const detail::TrackerModule& trackerModule() { return common::module<detail::TrackerModule>("trace"); }

void requireVideoFile(const std::string& path) {
  namespace fs = std::filesystem;
  if (!fs::exists(path)) throw std::runtime_error(path + ": video not found");
  if (!fs::is_regular_file(path)) throw std::runtime_error(path + ": video is not a file");
  if (fs::file_size(path) == 0) throw std::runtime_error(path + ": empty file (zero-length video)");
}

}  // namespace

LandmarkModel::LandmarkModel(const std::string& path) : impl_(trackerModule().load(path)) {}

LandmarkModel::~LandmarkModel() { trackerModule().free(impl_); }

double videoFrameRate(const std::string& path) {
  requireVideoFile(path);
  return image::probeVideo(path).fps;
}

Trace traceVideo(const std::string& path, const LandmarkModel& model, const TraceOptions& options,
                 const std::function<void(double)>& progress) {
  requireVideoFile(path);
  return trackerModule().trace(path, model.landmarks(), options, progress, image::probeVideo);
}

TracedFrame traceImage(const image::Image& image, const LandmarkModel& model, const TraceOptions& options) {
  return trackerModule().image(image, model.landmarks(), options);
}

std::vector<int> framesWithoutFace(const Trace& trace) {
  std::vector<int> out;
  for (const TracedFrame& f : trace.frames)
    if (!f.found) out.push_back(f.frame);
  return out;
}

std::vector<int> allFaceFrames(const Trace& trace) {
  std::vector<int> out;
  for (const TracedFrame& f : trace.frames)
    if (f.found) out.push_back(f.frame);
  return out;
}

std::string frameRanges(const std::vector<int>& frames) {
  std::ostringstream out;
  for (size_t i = 0; i < frames.size();) {
    size_t j = i;
    while (j + 1 < frames.size() && frames[j + 1] == frames[j] + 1) ++j;
    out << (i ? ", " : "") << frames[i];
    if (j > i) out << "-" << frames[j];
    i = j + 1;
  }
  return out.str();
}

namespace {

keys::MouthKey keyOf(const TracedFrame& f, double fps) {
  std::map<int, Eigen::Vector2d> points;
  for (int i = 0; i < 68; ++i) points[i] = f.points[i];
  return keys::keyFromDlib68(f.frame, f.frame / fps, points);
}

}  // namespace

std::vector<double> innerOpenings(const Trace& trace) {
  std::vector<double> out;
  for (const TracedFrame& f : trace.frames)
    out.push_back(f.found ? keys::innerOpening(keyOf(f, trace.fps)).value() : std::numeric_limits<double>::quiet_NaN());
  return out;
}

keys::KeySet keysFromTrace(const Trace& trace, const std::vector<int>& frames) {
  keys::KeySet set;
  set.fps = trace.fps;
  set.image_width = trace.image_width;
  set.image_height = trace.image_height;
  set.units = "px";
  set.source = trace.source;
  for (int n : frames)
    if (n >= 0 && n < int(trace.frames.size()) && trace.frames[n].found)
      set.keys.push_back(keyOf(trace.frames[n], trace.fps));
  return set;
}

}  // namespace phonoscope::trace
