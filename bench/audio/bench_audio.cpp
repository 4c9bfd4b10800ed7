// Speed of the sound-track analysis on one core. The counter "x_realtime" is seconds of
// audio analysed per second of wall time (the real-time factor); the brief asks for at
// least 300x on 60 s of 16 kHz mono. Material: espeak-ng speech, tiled to the length.
#include "audio/audio.h"
#include "synth_speech.h"

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

namespace phonoscope::audio {
namespace {

const char* kParagraph =
    "And now for something completely different. The quick brown fox jumps over the lazy "
    "dog. Peter Piper picked a peck of pickled peppers. She sells sea shells by the sea "
    "shore. I would like to buy a ticket to Edinburgh, please.";

// Speech at `rate_hz`, repeated to `seconds`.
Audio speech(double seconds, double rate_hz) {
  static const Audio once = resample(test::synthesise(kParagraph).audio, 16000);
  Audio base = resample(once, rate_hz);
  Audio out{{}, rate_hz};
  size_t n = static_cast<size_t>(seconds * rate_hz);
  while (out.samples.size() < n)
    out.samples.insert(
        out.samples.end(), base.samples.begin(),
        base.samples.begin() + std::min(base.samples.size(), n - out.samples.size()));
  return out;
}

void setRealTime(benchmark::State& state, double seconds) {
  state.counters["x_realtime"] =
      benchmark::Counter(seconds * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["audio_s"] = seconds;
}

// Read a 16 kHz mono WAV and analyse it: the `phonoscope analyse` work.
void BM_ReadAndAnalyse16k(benchmark::State& state) {
  const double seconds = state.range(0);
  auto path = std::filesystem::temp_directory_path() /
              ("phonoscope_bench_" + std::to_string(::getpid()) + ".wav");
  test::writeWav(path.string(), {speech(seconds, 16000), {}, {}});
  for (auto _ : state) benchmark::DoNotOptimize(analyse(readAudio(path.string()), 25));
  std::filesystem::remove(path);
  setRealTime(state, seconds);
}
BENCHMARK(BM_ReadAndAnalyse16k)->Arg(3)->Arg(60)->Arg(600)->Unit(benchmark::kMillisecond);

// Analysis alone, and with the resampling a 44.1 kHz track (the GRID clips) needs.
void BM_Analyse(benchmark::State& state) {
  const double seconds = state.range(0), rate = state.range(1);
  Audio audio = speech(seconds, rate);
  for (auto _ : state) benchmark::DoNotOptimize(analyse(audio, 25));
  setRealTime(state, seconds);
}
BENCHMARK(BM_Analyse)->Args({60, 16000})->Args({60, 44100})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace phonoscope::audio
