// Render speed on this machine (llvmpipe on the CPU): frames per second drawn and read
// back (front view, 640x480, 4x MSAA, the default face talking, or holding a pose), with
// and without posing the face each frame, without one of the mouth's parts (its cost), and
// the wall time of a 10 s clip at 25 fps encoded with its sound; the same talking face of
// another identity with a variation (the whole head moving), the variation's CPU work per
// frame and an identity's face built; the talking face drawn with a look of its own (vertex
// colours: the own-look path).
#include "face/face_model.h"
#include "face/identity.h"
#include "render/render.h"
#include "render/variation.h"

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

using namespace phonoscope;

namespace {

// Process CPU seconds (all threads: llvmpipe rasterises on its own threads). On a shared
// machine the CPU time per frame says what an idle one would do: cores / CPU per frame.
double cpu_s(int who) {
  rusage u{};
  getrusage(who, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
double processCpu_s() { return cpu_s(RUSAGE_SELF); }
double childrenCpu_s() { return cpu_s(RUSAGE_CHILDREN); }  // ffmpeg, once reaped

render::RenderOptions benchOptions() {
  render::RenderOptions o;  // front, 640x480, 4x MSAA, Phong
  return o;
}

const face::FaceModel& model() {
  static const face::FaceModel m = face::defaultFace();
  return m;
}

// A speaking-like pose for frame i: jaw and lip muscles on slow sines.
face::Pose talking(int i) {
  double t = i / 25.0;
  return {{"jaw", 0.3 + 0.3 * std::sin(2 * M_PI * 3 * t)},
          {"orbicularis_oris", 0.25 + 0.25 * std::sin(2 * M_PI * 1.3 * t)},
          {"zygomatic_major_l", 0.2 + 0.2 * std::sin(2 * M_PI * 0.7 * t)},
          {"zygomatic_major_r", 0.2 + 0.2 * std::sin(2 * M_PI * 0.7 * t)}};
}

// A second of talking (25 frames), posed beforehand.
const std::vector<face::TriangleMesh>& talkingMeshes() {
  static const std::vector<face::TriangleMesh> meshes = [] {
    std::vector<face::TriangleMesh> m;
    for (int i = 0; i < 25; ++i) m.push_back(face::poseMesh(model(), talking(i)));
    return m;
  }();
  return meshes;
}

// Draws meshes[i % n] (meshes[0] throughout when `held`) once an iteration, as many frames
// in flight as the renderer takes (as writeClip does); counts frames a second, CPU ms a
// frame and the triangles.
void drawFrames(benchmark::State& state, render::Renderer& renderer, const std::vector<face::TriangleMesh>& meshes,
                bool held = false) {
  renderer.render(meshes[0]);  // shaders compiled, buffers sized
  const double cpu0 = processCpu_s();
  std::size_t i = 0;
  for (auto _ : state) {
    if (renderer.pending() == renderer.capacity()) benchmark::DoNotOptimize(renderer.collect());
    renderer.submit(meshes[held ? 0 : i++ % meshes.size()]);
  }
  while (renderer.pending() > 0) renderer.collect();
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cpu_ms_per_frame"] = 1e3 * (processCpu_s() - cpu0) / double(state.iterations());
  state.counters["triangles"] = double(meshes[0].triangles.size());
}

// Frames drawn and read back at 4x MSAA (the target) and, for the ratio, with
// multisampling off: a talking
// face (every frame moves the lower face), and a held pose (the renderer redraws only
// what changed, so a held frame costs its read-out).
void BM_RenderFront640x480(benchmark::State& state) {
  const bool held = state.range(1) != 0;
  const std::vector<face::TriangleMesh>& meshes = talkingMeshes();
  render::RenderOptions options = benchOptions();
  options.samples = int(state.range(0));
  render::Renderer renderer(options);
  drawFrames(state, renderer, meshes, held);
}
BENCHMARK(BM_RenderFront640x480)
    ->ArgNames({"samples", "held"})
    ->Args({4, 0})
    ->Args({1, 0})
    ->Args({4, 1})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);

// The same talking face with a look of its own (render/detail/own_look.h): vertex colours,
// each vertex its material's colour, so the own-look program and its split vertex buffers
// draw it. Against BM_RenderFront640x480/samples:4/held:0, that path's per-frame cost.
void BM_RenderOwnLookFront640x480Msaa4(benchmark::State& state) {
  static const std::vector<face::TriangleMesh> meshes = [] {
    std::vector<face::TriangleMesh> m = talkingMeshes();
    for (face::TriangleMesh& mesh : m)
      for (face::Material material : mesh.materials) {
        const glm::dvec3 c = face::linearRgb(material);
        mesh.vertex_colours.emplace_back(c.r, c.g, c.b, 1.0);
      }
    return m;
  }();
  render::Renderer renderer(benchOptions());
  drawFrames(state, renderer, meshes);
}
BENCHMARK(BM_RenderOwnLookFront640x480Msaa4)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(3.0);

// The talking face of another identity with a variation (render/variation.h): its camera,
// lights and palette, and every frame's mesh moved by the head motion, so the renderer
// redraws the whole head each frame (a still head redraws only the lower face). Against
// BM_RenderFront640x480/samples:4/held:0, the per-frame cost of the variation.
void BM_RenderVariedFront640x480Msaa4(benchmark::State& state) {
  static const face::Identity identity = face::identityFromSeed(5);
  static const face::FaceModel face = face::identityFace(identity);
  const render::Variation variation = render::variationFromSeed(9);
  std::vector<face::TriangleMesh> meshes;
  for (int i = 0; i < 25; ++i) {
    meshes.push_back(face::poseMesh(face, talking(i)));
    render::moveHead(meshes.back(), render::headMotionAt(variation, i / 25.0));
  }
  render::RenderOptions options = benchOptions();
  options.palette = face::identityPalette(identity);
  render::applyVariation(variation, options);
  render::Renderer renderer(options);
  drawFrames(state, renderer, meshes);
}
BENCHMARK(BM_RenderVariedFront640x480Msaa4)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(3.0);

// The variation's work on the CPU per frame: the head motion at the frame's time, the mesh
// copied and moved by it, and the blink looked up (what renderTracks adds to a frame).
void BM_VariationPerFrame(benchmark::State& state) {
  const render::Variation variation = render::variationFromSeed(9);
  const std::vector<double> blinks = render::blinkStarts(variation, 600);
  const face::TriangleMesh& mesh = talkingMeshes()[0];
  int i = 0;
  for (auto _ : state) {
    const double t = i++ / 25.0;
    benchmark::DoNotOptimize(render::blinkAt(variation, blinks, t));
    face::TriangleMesh moved = mesh;
    render::moveHead(moved, render::headMotionAt(variation, t));
    benchmark::DoNotOptimize(moved.positions.data());
  }
}
BENCHMARK(BM_VariationPerFrame)->Unit(benchmark::kMicrosecond);

// An identity's face built (the head for its proportions and the rig placed on it): what
// a clip of another identity pays once.
void BM_IdentityFace(benchmark::State& state) {
  std::uint64_t seed = 1;
  for (auto _ : state) benchmark::DoNotOptimize(face::identityFace(face::identityFromSeed(seed++)));
}
BENCHMARK(BM_IdentityFace)->Unit(benchmark::kMillisecond)->Iterations(10);

// The talking face without a part's triangles (its vertices stay, unused): the part's
// cost per frame is the difference from BM_RenderFront640x480 (samples 4, held 0).
enum class Part { Tongue, Teeth, Cavity, HairAndShoulders };
face::TriangleMesh withoutPart(const face::PosedFace& posed, Part part) {
  const face::PosedFace::Part& p = part == Part::Tongue ? posed.tongue
                                  : part == Part::Teeth ? posed.lower_teeth
                                  : part == Part::Cavity ? posed.cavity
                                                         : posed.shoulders;
  face::TriangleMesh mesh = posed.mesh;
  std::size_t first = p.first_triangle, end = p.end_triangle;
  if (part == Part::Teeth) first = posed.upper_teeth.first_triangle;  // both arches (appended in a row)
  if (part == Part::HairAndShoulders) first = posed.hair.first_triangle;  // appended in a row
  mesh.triangles.erase(mesh.triangles.begin() + long(first), mesh.triangles.begin() + long(end));
  return mesh;
}

void BM_RenderFront640x480Msaa4Without(benchmark::State& state) {
  std::vector<face::TriangleMesh> meshes;
  for (int i = 0; i < 25; ++i) meshes.push_back(withoutPart(face::poseFace(model(), talking(i)), Part(state.range(0))));
  render::Renderer renderer(benchOptions());
  drawFrames(state, renderer, meshes);
}
BENCHMARK(BM_RenderFront640x480Msaa4Without)
    ->ArgNames({"part"})  // 0 tongue, 1 teeth, 2 cavity, 3 hair and shoulders
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);

// Posing one talking frame (the mesh the renderer is given), the tongue included.
void BM_PoseFace(benchmark::State& state) {
  int i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(face::poseFace(model(), talking(i++ % 25)));
}
BENCHMARK(BM_PoseFace)->Unit(benchmark::kMillisecond);

// The same with the face posed anew every frame (what a clip costs before encoding).
void BM_PoseAndRenderFront640x480Msaa4(benchmark::State& state) {
  render::Renderer renderer(benchOptions());
  renderer.render(face::poseMesh(model(), talking(0)));
  int i = 0;
  for (auto _ : state) {
    face::TriangleMesh mesh = face::poseMesh(model(), talking(i++));
    if (renderer.pending() == renderer.capacity()) benchmark::DoNotOptimize(renderer.collect());
    renderer.submit(mesh);
  }
  while (renderer.pending() > 0) renderer.collect();
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PoseAndRenderFront640x480Msaa4)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(3.0);

// Files the benchmark makes, beside its binary in the build folder.
std::filesystem::path buildFile(const std::string& name) {
  return std::filesystem::read_symlink("/proc/self/exe").parent_path() / name;
}

// A 10 s sine tone made by ffmpeg's lavfi source.
std::string tenSecondWav() {
  static const std::string path = [] {
    std::string p = buildFile("bench_10s.wav").string();
    std::string command = "ffmpeg -nostdin -v error -y -f lavfi -i sine=frequency=220:sample_rate=44100:duration=10 " + p;
    if (std::system(command.c_str()) != 0) return std::string();
    return p;
  }();
  return path;
}

// 250 frames posed, rendered and encoded (H.264 veryfast + AAC) in one ffmpeg run.
void BM_Clip10sAt25FpsWithSound(benchmark::State& state) {
  std::string wav = tenSecondWav();
  if (wav.empty()) {
    state.SkipWithError("ffmpeg cannot make the test sound");
    return;
  }
  std::string out = buildFile("bench_clip.mp4").string();
  render::ClipOptions clip;
  clip.render = benchOptions();
  clip.fps = 25;
  clip.audio = wav;
  double cpu0 = processCpu_s() + childrenCpu_s();
  for (auto _ : state) {
    std::filesystem::remove(out);
    render::writeClip([](int i) { return face::poseMesh(model(), talking(i)); }, clip, out);
  }
  std::filesystem::remove(out);
  // Seconds of clip per second of wall time.
  state.counters["realtime_factor"] =
      benchmark::Counter(10.0 * double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["frames"] = 250;
  state.counters["cpu_s_per_clip"] = (processCpu_s() + childrenCpu_s() - cpu0) / double(state.iterations());
}
BENCHMARK(BM_Clip10sAt25FpsWithSound)->UseRealTime()->Unit(benchmark::kSecond)->Iterations(3);

}  // namespace
