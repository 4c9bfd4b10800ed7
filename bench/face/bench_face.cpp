// Face model speed: poses per second for the mouth model (what the fit evaluates), with the
// lips tessellated at the default resolution, and for the whole posed head mesh.
#include "face/face_model.h"
#include "face/measurements.h"

#include <benchmark/benchmark.h>

#include <random>

using namespace phonoscope::face;

namespace {

std::vector<std::vector<double>> randomParameters(const MouthModel& model, int count) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> t(0, 1);
  std::vector<std::vector<double>> all;
  for (int k = 0; k < count; ++k) {
    Pose pose;
    for (const auto& name : mouthParameters()) pose[name] = t(rng);
    all.push_back(parameterVector(model.rig(), pose));
  }
  return all;
}

// Control points and all named mouth points (the fit's inner loop).
void BM_MouthModelEvaluate(benchmark::State& state) {
  MouthModel model(defaultRig());
  auto params = randomParameters(model, 64);
  std::vector<Vec3> control(model.controlCount()), points(model.pointNames().size());
  size_t k = 0;
  for (auto _ : state) {
    model.evaluate(params[k++ % params.size()].data(), control.data(), points.data());
    benchmark::DoNotOptimize(points.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MouthModelEvaluate);

// One pose evaluated, measured (width, heights, area, protrusion) and the lips
// tessellated at the default n = 8.
void BM_MouthPoseMeasureTessellate(benchmark::State& state) {
  MouthModel model(defaultRig());
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> t(0, 1);
  std::vector<Pose> poses(64);
  for (auto& p : poses)
    for (const auto& name : mouthParameters()) p[name] = t(rng);
  std::vector<Vec3> control(model.controlCount()), points(model.pointNames().size());
  LipTessellation tessellation(model.rig().lips, static_cast<int>(state.range(0)));
  size_t k = 0;
  for (auto _ : state) {
    const Pose& pose = poses[k++ % poses.size()];
    MouthMeasures m = measureMouth(model, pose);
    std::vector<double> params = parameterVector(model.rig(), pose);
    model.evaluate(params.data(), control.data(), points.data());
    LipSurface lips = tessellation.evaluate(control);
    benchmark::DoNotOptimize(lips.mesh.positions.data());
    benchmark::DoNotOptimize(m.area_mm2);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MouthPoseMeasureTessellate)->Arg(8)->Arg(16);

}  // namespace

namespace {

// The whole posed head (skin, lips, teeth, cavity, eyes) as one mesh.
void BM_PoseMesh(benchmark::State& state) {
  static const FaceModel face = defaultFace();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> t(0, 1);
  std::vector<Pose> poses(64);
  for (auto& p : poses)
    for (const auto& name : mouthParameters()) p[name] = t(rng);
  PoseOptions options;
  options.lip_samples = static_cast<int>(state.range(0));
  size_t k = 0;
  for (auto _ : state) {
    TriangleMesh mesh = poseMesh(face, poses[k++ % poses.size()], options);
    benchmark::DoNotOptimize(mesh.positions.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PoseMesh)->Arg(8)->Arg(16);

}  // namespace
