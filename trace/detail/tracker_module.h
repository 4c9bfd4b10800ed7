// Internal to the trace library (trace/detail/): the table of the tracker's module
// (common/module.h), phonoscope-trace.so, which holds dlib's face detector and shape
// predictor (and OpenCV's image processing) so that only the commands that trace load them.
#pragma once

#include "image/video.h"
#include "trace/trace.h"

#include <functional>
#include <string>

namespace phonoscope::trace::detail {

struct Landmarks;  // the loaded detector and 68-point predictor (the module's)

struct TrackerModule {
  Landmarks* (*load)(const std::string& path);  // throws "path: problem"
  void (*free)(Landmarks* landmarks);
  // probe: the host's image::probeVideo, which remembers what it found (the module's own
  // copy of the image library would probe the file again).
  Trace (*trace)(const std::string& path, const Landmarks& landmarks, const TraceOptions& options,
                 const std::function<void(double)>& progress, image::VideoProber probe);
  TracedFrame (*image)(const image::Image& image, const Landmarks& landmarks, const TraceOptions& options);
};

}  // namespace phonoscope::trace::detail
