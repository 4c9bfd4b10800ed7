// Internal to the trace library (trace/detail/): the table of the tracker's module
// (common/module.h), phonoscope-trace.so, which holds dlib's face detector and shape
// predictor (and OpenCV's image processing) so that only the commands that trace load them.
#pragma once

#include "trace/trace.h"

#include <functional>
#include <string>

namespace phonoscope::trace::detail {

struct Landmarks;  // the loaded detector and 68-point predictor (the module's)

struct TrackerModule {
  Landmarks* (*load)(const std::string& path);  // throws "path: problem"
  void (*free)(Landmarks* landmarks);
  Trace (*trace)(const std::string& path, const Landmarks& landmarks, const TraceOptions& options,
                 const std::function<void(double)>& progress);
  TracedFrame (*image)(const image::Image& image, const Landmarks& landmarks, const TraceOptions& options);
};

}  // namespace phonoscope::trace::detail
