// Export speed on speech-like tracks at 25 fps: Rhubarb TSV (every frame's mouth measured
// through the face model), ARKit weights (every frame solved against the blendshape basis;
// BM_ArkitFrame is one frame's solve) and binary glTF (targets baked, every frame's blend
// checked against face::poseMesh, up to 250 frames). Reported per second of dialogue: the
// real-time factor is 1 / (seconds per second of dialogue).
#include "exporters/blendshapes.h"
#include "exporters/exporter.h"
#include "face/rig.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <sstream>

namespace phonoscope::exporters {
namespace {

speechmap::FrameTracks speechTracks(double seconds) {
  speechmap::FrameTracks in;
  in.fps = 25;
  in.frame_count = int(seconds * in.fps);
  for (int f = 0; f < in.frame_count; ++f) {  // syllables at ~4 Hz, rounding at ~1 Hz
    double t = f / in.fps;
    in.tracks["jaw"].push_back(0.35 * std::pow(std::sin(M_PI * 4 * t), 2));
    in.tracks["orbicularis_oris"].push_back(0.6 * std::max(0.0, std::sin(2 * M_PI * t)));
    in.tracks["risorius_l"].push_back(0.3 * std::max(0.0, -std::sin(2 * M_PI * t)));
    in.tracks["risorius_r"].push_back(in.tracks["risorius_l"].back());
  }
  return in;
}

void exportBench(benchmark::State& state, const char* format) {
  const double seconds = double(state.range(0));
  const speechmap::FrameTracks in = speechTracks(seconds);
  const Exporter& exporter = findExporter(format);
  ExportOptions options;
  options.source = "bench";
  std::size_t bytes = 0;
  for (auto _ : state) {
    std::ostringstream out;
    exporter.write(in, options, out);
    bytes = out.str().size();
  }
  state.counters["bytes"] = double(bytes);
  state.counters["dialogue_s_per_s"] = benchmark::Counter(seconds, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_RhubarbTsv(benchmark::State& state) { exportBench(state, "rhubarb-tsv"); }
void BM_Arkit(benchmark::State& state) { exportBench(state, "arkit"); }
void BM_Visemes(benchmark::State& state) { exportBench(state, "visemes"); }
void BM_Gltf(benchmark::State& state) { exportBench(state, "gltf"); }

// One frame's ARKit solve (mouth points posed, bounded least squares), over the frames of
// ten seconds of speech in turn.
void BM_ArkitFrame(benchmark::State& state) {
  const speechmap::FrameTracks in = speechTracks(10);
  const face::MouthModel model(face::defaultRig());
  const ArkitSolver solver(model);
  int f = 0;
  double error = 0;
  for (auto _ : state) {
    error += solver.solve(speechmap::snapshot(in, f)).fit_rms_mm;
    f = (f + 1) % in.frame_count;
  }
  benchmark::DoNotOptimize(error);
}

BENCHMARK(BM_RhubarbTsv)->Arg(10)->Arg(60)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Arkit)->Arg(10)->Arg(60)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Visemes)->Arg(10)->Arg(60)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ArkitFrame)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Gltf)->Arg(10)->Arg(60)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace phonoscope::app
