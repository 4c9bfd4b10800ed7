// The trace stage: video of the actor to mouth keys (trace/), with the keys at the
// accents of the video's own sound track (audio/).
#include "pipeline/pipeline.h"

#include <chrono>
#include <future>

namespace phonoscope::pipeline {

TracedKeys traceKeys(const TraceRequest& request) {
  // The sound's accents are found while the landmark model loads.
  std::future<std::vector<int>> accents;
  if (request.choice == KeyChoice::AtAccents)
    accents = std::async(std::launch::async, [&request] { return trace::videoAccentFrames(request.video); });
  const trace::LandmarkModel model(request.landmark_model);
  TracedKeys out;
  const auto start = std::chrono::steady_clock::now();
  out.trace = trace::traceVideo(request.video, model, request.options, request.progress);
  out.trace_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.faceless = trace::framesWithoutFace(out.trace);
  const std::vector<double> opening = trace::innerOpenings(out.trace);
  std::vector<int> frames;
  switch (request.choice) {
    case KeyChoice::AllFrames: frames = trace::allFaceFrames(out.trace); break;
    case KeyChoice::Every: frames = trace::keysEvery(opening, request.every); break;
    case KeyChoice::AtAccents: frames = trace::keysAtAccents(accents.get(), opening); break;
  }
  out.keys = trace::keysFromTrace(out.trace, frames);
  return out;
}

}  // namespace phonoscope::pipeline
