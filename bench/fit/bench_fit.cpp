// The fit's speed: keys per second on one core and Levenberg-Marquardt iterations per key,
// on a thesis-sized sequence (Investigation 4: 75 keys) of synthetic dlib-style keys.
#include "fitting/fit.h"
#include "keys/keys.h"
#include "trace/trace.h"
#include "synthetic.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>

namespace phonoscope::fitting {
namespace {

const face::MouthModel& model() {
  static const face::MouthModel m(face::defaultRig());
  return m;
}

// A speaking-like sequence: each key's tensions a random step from the previous one's.
keys::KeySet sequence(int keys, synthetic::References references = synthetic::References::kLandmarks) {
  std::mt19937 rng(7);
  std::normal_distribution<double> step(0.0, 0.12);
  std::vector<face::Pose> poses;
  face::Pose pose = synthetic::randomPose(rng);
  for (int k = 0; k < keys; ++k) {
    for (auto& [name, t] : pose) t = std::clamp(t + step(rng), 0.0, name == "jaw" ? 0.8 : 0.7);
    poses.push_back(pose);
  }
  synthetic::KeyOptions options;
  options.references = references;
  return synthetic::keySet(model(), poses, options, rng);
}

void report(benchmark::State& state, const FitResult& last, size_t keys) {
  state.counters["keys/s"] = benchmark::Counter(double(keys), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["iterations/key"] = last.summary.mean_iterations;
  state.counters["median_residual_%"] = last.summary.median_residual_pct;
}

// Warm started from the previous key (the normal use).
void BM_FitSequenceWarm(benchmark::State& state) {
  const keys::KeySet keys = sequence(static_cast<int>(state.range(0)));
  FitResult last;
  for (auto _ : state) {
    last = fitKeys(keys, model(), FitOptions{}, "bench");
    benchmark::DoNotOptimize(last);
  }
  report(state, last, keys.keys.size());
}
BENCHMARK(BM_FitSequenceWarm)->Arg(75)->Unit(benchmark::kMillisecond);

// The same keys through a neutral key and head-motion compensation (dlib-style input).
void BM_FitSequenceNeutral(benchmark::State& state) {
  keys::KeySet keys = sequence(static_cast<int>(state.range(0)), synthetic::References::kAnonymous);
  std::mt19937 rng(3);
  synthetic::KeyOptions options;
  options.references = synthetic::References::kAnonymous;
  keys.keys.insert(keys.keys.begin(), synthetic::key(model(), {}, 0, keys.fps, options, rng));
  for (size_t k = 1; k < keys.keys.size(); ++k) keys.keys[k].frame += 1, keys.keys[k].time_s = keys.keys[k].frame / keys.fps;
  FitResult last;
  for (auto _ : state) {
    last = fitKeys(keys, model(), FitOptions{}, "bench");
    benchmark::DoNotOptimize(last);
  }
  report(state, last, keys.keys.size());
}
BENCHMARK(BM_FitSequenceNeutral)->Arg(75)->Unit(benchmark::kMillisecond);

// Every key from rest: what the warm start saves.
void BM_FitKeysCold(benchmark::State& state) {
  const keys::KeySet keys = sequence(static_cast<int>(state.range(0)));
  const ModelSpace space = toModelSpace(keys, model(), {}, "bench");
  std::vector<KeyFit> fits(space.keys.size());
  for (auto _ : state) {
    for (size_t k = 0; k < space.keys.size(); ++k) fits[k] = fitKey(space.keys[k], model(), FitOptions{});
    benchmark::DoNotOptimize(fits);
  }
  FitResult last;
  last.summary = summarise(fits);
  report(state, last, fits.size());
}
BENCHMARK(BM_FitKeysCold)->Arg(75)->Unit(benchmark::kMillisecond);

// With temporal smoothing: the independent fits, then all keys solved together.
void BM_FitSequenceSmoothed(benchmark::State& state) {
  const keys::KeySet keys = sequence(static_cast<int>(state.range(0)));
  FitOptions options;
  options.smooth_weight = 1.0;
  FitResult last;
  for (auto _ : state) {
    last = fitKeys(keys, model(), options, "bench");
    benchmark::DoNotOptimize(last);
  }
  report(state, last, keys.keys.size());
}
BENCHMARK(BM_FitSequenceSmoothed)->Arg(75)->Unit(benchmark::kMillisecond);

// Real keys: a GRID clip traced with dlib, every frame a key (75), when the clip is there.
void BM_FitGridClip(benchmark::State& state) {
  const std::string clip = PHONOSCOPE_SHARED_DIR "/corpora/grid/bbaf2n.mpg";
  if (!std::filesystem::exists(clip)) {
    state.SkipWithError("GRID clip bbaf2n.mpg not found");
    return;
  }
  static const keys::KeySet keys = [&] {
    const trace::Trace traced = trace::traceVideo(clip, trace::LandmarkModel());
    return trace::keysFromTrace(traced, trace::allFaceFrames(traced));
  }();
  FitResult last;
  for (auto _ : state) {
    last = fitKeys(keys, model(), FitOptions{}, clip);
    benchmark::DoNotOptimize(last);
  }
  report(state, last, keys.keys.size());
}
BENCHMARK(BM_FitGridClip)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace phonoscope::fitting
