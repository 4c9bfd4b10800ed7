// Tracing speed: a whole GRID clip (360x288, 25 fps) read, detected, tracked and
// stabilised per iteration. Reports frames per second (fps, wall clock), the ratio to
// the video's own 25 fps (realtime_factor), the CPU time of all threads per frame and
// the share of frames that needed a fresh detection on the whole frame.
#include "trace/trace.h"

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <filesystem>

namespace trace = phonoscope::trace;

namespace {

double processCpuSeconds() {  // all threads
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

const trace::LandmarkModel& model() {
  static const trace::LandmarkModel m;
  return m;
}

void traceClip(benchmark::State& state, const char* name, int samples) {
  std::string path = std::string(PHONOSCOPE_SHARED_DIR) + "/corpora/grid/" + name + ".mpg";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("GRID clip not found: " + path).c_str());
    return;
  }
  trace::TraceOptions options;
  options.predict_samples = samples;
  model();
  int64_t frames = 0, fresh = 0;
  double cpu_start = processCpuSeconds();
  for (auto _ : state) {
    trace::Trace trace = trace::traceVideo(path, model(), options);
    frames += int64_t(trace.frames.size());
    for (const trace::TracedFrame& f : trace.frames) fresh += f.detected;
    benchmark::DoNotOptimize(trace.frames.data());
  }
  state.SetItemsProcessed(frames);
  state.counters["fps"] = benchmark::Counter(double(frames), benchmark::Counter::kIsRate);
  state.counters["realtime_factor"] = benchmark::Counter(double(frames) / 25.0, benchmark::Counter::kIsRate);
  state.counters["fresh_detection_share"] = double(fresh) / double(frames);
  // CPU time of all threads per frame: what the speed is on an otherwise idle machine.
  state.counters["cpu_ms_per_frame"] = 1e3 * (processCpuSeconds() - cpu_start) / double(frames);
}

}  // namespace

BENCHMARK_CAPTURE(traceClip, bbaf2n, "bbaf2n", 4)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(traceClip, swiz3n, "swiz3n", 4)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(traceClip, bbaf2n_one_prediction, "bbaf2n", 1)->Unit(benchmark::kMillisecond)->UseRealTime();
