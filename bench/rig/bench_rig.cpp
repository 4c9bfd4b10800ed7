// Rigging a big head (40.6k vertices, past the 30k of the target): the procedural head made
// at a finer density, without teeth or cavity (tests/character/test_head.h), written as OBJ. BM_RigProcess times
// `phonoscope rig HEAD.obj` as a user waits for it (the front render, the landmark model,
// the rigging, the character file; the model's cache made by a first, untimed run);
// BM_RigCharacter the rigging alone from the head's own landmarks.
#include "common/subprocess.h"
#include "face/character.h"
#include "face/face_model.h"
#include "test_head.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <unistd.h>

namespace phonoscope {
namespace {

namespace fs = std::filesystem;

fs::path scratch() { return fs::temp_directory_path() / ("phonoscope_bench_rig_" + std::to_string(::getpid())); }

struct Head {
  face::TriangleMesh mesh;
  std::map<std::string, face::Vec3> landmarks;
  std::string path;
};

const Head& head() {
  static const Head h = [] {
    face::HeadOptions o;
    o.mouth_ring_samples = 16;
    o.face_row_step_deg = 0.9;
    o.back_step_deg = 2.6;
    const test::TestHead made = test::headWithoutMouthInterior(o, 16);
    Head out{made.mesh, made.landmarks, ""};
    fs::create_directories(scratch());
    out.path = (scratch() / "head.obj").string();
    face::writeMesh(out.mesh, out.path);
    return out;
  }();
  return h;
}

void BM_RigProcess(benchmark::State& state) {
  const std::vector<std::string> argv{PHONOSCOPE_CLI, "--quiet", "--force", "rig", head().path, "-o",
                                      (scratch() / "head.character.json").string()};
  if (common::runProgram(argv).status != 0) return state.SkipWithError("rig failed");
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const common::ProgramResult r = common::runProgram(argv);
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (r.status != 0) state.SkipWithError("rig failed");
  }
  state.counters["vertices"] = double(head().mesh.positions.size());
}
BENCHMARK(BM_RigProcess)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_RigCharacter(benchmark::State& state) {
  const face::TriangleMesh mesh = face::readHeadMesh(head().path);
  for (auto _ : state) benchmark::DoNotOptimize(face::rigCharacter(mesh, head().landmarks, "head", "given"));
  state.counters["vertices"] = double(mesh.positions.size());
}
BENCHMARK(BM_RigCharacter)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace
}  // namespace phonoscope
