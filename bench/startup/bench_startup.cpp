// Whole-process wall times of the commands a user waits for first, the program started
// afresh each time as a user starts it: `phonoscope --help`, `analyse` of 60 s of 16 kHz
// speech, `trace` of the 3 s GRID clip bbaf2n (targets: 30 ms, 0.10 s and 1 s). The
// tracker's model cache (trace/module/) is made by a first, untimed run.
#include "audio/audio.h"
#include "common/subprocess.h"
#include "synth_speech.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

namespace phonoscope {
namespace {

namespace fs = std::filesystem;

const char* kParagraph =
    "And now for something completely different. The quick brown fox jumps over the lazy "
    "dog. Peter Piper picked a peck of pickled peppers. She sells sea shells by the sea "
    "shore. I would like to buy a ticket to Edinburgh, please.";

fs::path scratch() { return fs::temp_directory_path() / ("phonoscope_bench_startup_" + std::to_string(::getpid())); }

// 60 s of espeak-ng speech at 16 kHz, tiled.
std::string minuteOfSpeech() {
  static const std::string path = [] {
    fs::create_directories(scratch());
    audio::test::Speech speech = audio::test::synthesise(kParagraph);
    const audio::Audio once = audio::resample(speech.audio, 16000);
    audio::Audio minute{{}, 16000};
    while (minute.samples.size() < 60 * 16000)
      minute.samples.insert(minute.samples.end(), once.samples.begin(),
                            once.samples.begin() + std::min(once.samples.size(), 60 * 16000 - minute.samples.size()));
    speech.audio = minute;
    const std::string p = (scratch() / "minute.wav").string();
    audio::test::writeWav(p, speech);
    return p;
  }();
  return path;
}

// Runs the program with `args` once per iteration, timed on the wall clock.
void timeProcess(benchmark::State& state, const std::vector<std::string>& args) {
  std::vector<std::string> argv{PHONOSCOPE_CLI};
  argv.insert(argv.end(), args.begin(), args.end());
  if (common::runProgram(argv).status != 0) {  // once untimed: caches made, pages warm
    state.SkipWithError("the command failed");
    return;
  }
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const common::ProgramResult r = common::runProgram(argv);
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (r.status != 0) state.SkipWithError("the command failed");
  }
}

void BM_Help(benchmark::State& state) { timeProcess(state, {"--help"}); }
BENCHMARK(BM_Help)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(2);

void BM_Analyse60s(benchmark::State& state) {
  timeProcess(state, {"--quiet", "--force", "analyse", minuteOfSpeech(), "-o", (scratch() / "a.json").string()});
}
BENCHMARK(BM_Analyse60s)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(2);

void BM_TraceGridClip(benchmark::State& state) {
  const std::string clip = PHONOSCOPE_SHARED_DIR "/corpora/grid/bbaf2n.mpg";
  if (!fs::exists(clip)) return state.SkipWithError("GRID clip bbaf2n.mpg not found");
  fs::create_directories(scratch());
  timeProcess(state, {"--quiet", "--force", "trace", clip, "-o", (scratch() / "k.json").string()});
}
BENCHMARK(BM_TraceGridClip)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace
}  // namespace phonoscope
