// The whole pipeline in one go: trace, fit, sync and render from the actor's video, or
// align, sync and render from a transcript, each stage timed.
#include "pipeline/pipeline.h"

#include "face/face_model.h"

#include <chrono>
#include <future>

namespace phonoscope::pipeline {
namespace {

template <class Stage>
auto timed(const char* name, std::vector<StageTime>& stages, Stage stage) {
  const auto start = std::chrono::steady_clock::now();
  auto result = stage();
  stages.push_back({name, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()});
  return result;
}

}  // namespace

void warmUpRenderer() {
  render::RenderOptions one;
  one.threads = 1, one.width = one.height = 64;
  render::Renderer(one).render(face::poseMesh(face::defaultFace(), {}));
}

RunResult runPipeline(const RunRequest& request, const std::string& path) {
  std::future<void> warm = std::async(std::launch::async, warmUpRenderer);
  RunResult out;
  const audio::Audio sound = audio::readSoundTrack(request.audio);
  out.sound_s = sound.duration_s();
  if (!request.video.empty()) {
    TraceRequest trace;
    trace.video = request.video;
    trace.progress = request.trace_progress;
    const keys::KeySet keys = timed("trace", out.stages, [&] { return traceKeys(trace).keys; });
    out.sync = timed("sync", out.stages, [&] { return syncFromKeys(sound, keys, request.sync, request.video); });
  } else {
    out.sync = timed("sync", out.stages, [&] { return syncFromTranscript(sound, request.transcript, request.sync); });
  }
  warm.get();
  RenderRequest render = request.render;
  render.clip.frame_count = soundFrames(sound, render.clip.fps > 0 ? render.clip.fps : out.sync.tracks.fps);
  render.clip.progress = request.render_progress;
  timed("render", out.stages, [&] {
    renderTracks(out.sync.tracks, render, path);
    return 0;
  });
  return out;
}

}  // namespace phonoscope::pipeline
