// Batch throughput: 20 clips of three seconds each, synced from their transcripts and
// rendered at 320x240, 25 fps, with sound; clips per minute with --jobs 1 and --jobs 2
// (the batch's workers are processes, so two jobs on two cores should near double it), and
// with two jobs when every row has an identity and a variation (varied:1: seeds 1..20).
// The speech is espeak-ng's, padded with silence to exactly 3 s by ffmpeg.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <sys/resource.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

constexpr int kClips = 20;
constexpr double kClipSeconds = 3.0;

void run(const std::string& command) {
  if (std::system((command + " > /dev/null 2>&1 < /dev/null").c_str()) != 0)
    throw std::runtime_error("failed: " + command);
}

// GRID-like sentences (command colour preposition letter digit adverb), one per clip.
std::string sentence(int i) {
  const char* command[] = {"bin", "lay", "place", "set"};
  const char* colour[] = {"blue", "green", "red", "white"};
  const char* preposition[] = {"at", "by", "in", "with"};
  const char* letter[] = {"f", "g", "d", "t", "s"};  // each sentence aligns
  const char* digit[] = {"one", "two", "three", "four", "five", "six", "seven"};
  const char* adverb[] = {"again", "now", "please", "soon"};
  return std::string(command[i % 4]) + " " + colour[(i / 4) % 4] + " " + preposition[(i + 1) % 4] + " " +
         letter[i % 5] + " " + digit[i % 7] + " " + adverb[(i / 2) % 4];
}

// The speech and the manifest, made once, removed at exit.
struct Folder {
  fs::path path;
  ~Folder() { fs::remove_all(path); }
};

const fs::path& material() {
  static const Folder folder{[] {
    fs::path d = fs::temp_directory_path() / ("phonoscope_bench_batch_" + std::to_string(::getpid()));
    fs::create_directories(d);
    std::ofstream manifest(d / "manifest.csv"), varied(d / "varied.csv");
    manifest << "audio,transcript\n";
    varied << "audio,transcript,identity,variation\n";
    for (int i = 0; i < kClips; ++i) {
      const std::string raw = (d / "raw.wav").string(), wav = "s" + std::to_string(i) + ".wav";
      run("espeak-ng -s 150 -w '" + raw + "' '" + sentence(i) + "'");
      run("ffmpeg -nostdin -y -v error -i '" + raw + "' -af apad=whole_dur=" + std::to_string(kClipSeconds) + " -t " +
          std::to_string(kClipSeconds) + " '" + (d / wav).string() + "'");
      manifest << wav << "," << sentence(i) << "\n";
      varied << wav << "," << sentence(i) << "," << i + 1 << "," << i + 1 << "\n";
    }
    return d;
  }()};
  return folder.path;
}

double childCpu_s() {
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec + 1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// Counters: clips per minute of wall time, CPU seconds per clip (all the batch's processes),
// and cores kept busy (CPU over wall time; two jobs on an idle 2-core machine near 2).
void BM_BatchClipsPerMinute(benchmark::State& state) {
  const fs::path& d = material();
  const int jobs = int(state.range(0));
  const std::string manifest = state.range(1) ? "varied.csv" : "manifest.csv";
  double wall_s = 0, cpu_s = 0;
  for (auto _ : state) {
    const fs::path out = d / ("out" + std::to_string(jobs) + manifest);
    fs::remove_all(out);
    const double cpu0 = childCpu_s();
    const auto t0 = std::chrono::steady_clock::now();
    run(std::string("'") + PHONOSCOPE_CLI + "' --quiet batch '" + (d / manifest).string() +
        "' --size 320x240 --fps 25 --jobs " + std::to_string(jobs) + " -o '" + out.string() + "'");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.SetIterationTime(seconds);
    wall_s += seconds, cpu_s += childCpu_s() - cpu0;
  }
  const double clips = double(kClips) * state.iterations();
  state.counters["clips_per_min"] = clips * 60.0 / wall_s;
  state.counters["cpu_s_per_clip"] = cpu_s / clips;
  state.counters["cores_busy"] = cpu_s / wall_s;
}
BENCHMARK(BM_BatchClipsPerMinute)
    ->ArgNames({"jobs", "varied"})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({2, 1})
    ->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);

}  // namespace
