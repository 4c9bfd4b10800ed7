// Phonetic path speed: PocketSphinx alignment of the transcript plus the tension tracks, on
// a GRID clip and a pocketsphinx-testdata recording. The "realtime" counter is seconds of
// sound handled per second (the real-time factor); the issue asks for at least 5.
#include "audio/audio.h"
#include "common/frames.h"
#include "recognition/align.h"
#include "speechmap/speechmap.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <unistd.h>

namespace sm = phonoscope::speechmap;
namespace fs = std::filesystem;
namespace recognition = phonoscope::recognition;
namespace common = phonoscope::common;

namespace {

struct Speech {
  phonoscope::audio::Audio audio;
  std::string transcript;
};

Speech gridClip() {
  const fs::path clip = fs::path(PHONOSCOPE_SHARED_DIR) / "corpora/grid/bbaf2n.mpg";
  if (!fs::exists(clip)) return {};
  const fs::path wav = fs::temp_directory_path() / ("bench_speechmap_" + std::to_string(::getpid()) + ".wav");
  const std::string command = "ffmpeg -nostdin -loglevel error -y -i '" + clip.string() +
                              "' -vn -ac 1 -ar 16000 -c:a pcm_s16le '" + wav.string() + "'";
  if (std::system(command.c_str()) != 0) return {};
  Speech s{phonoscope::audio::readAudio(wav.string()), "bin blue at f two now"};
  fs::remove(wav);
  return s;
}

Speech testdataRecording() {
  const fs::path wav = "/usr/share/pocketsphinx/test/data/librivox/sense_and_sensibility_01_austen_64kb-0870.wav";
  if (!fs::exists(wav)) return {};
  return {phonoscope::audio::readAudio(wav.string()),
          "and mister john dashwood had then leisure to consider how much there might be "
          "prudently in his power to do for them"};
}

recognition::Aligner& aligner() {
  static recognition::Aligner instance;
  return instance;
}

void phoneticPath(benchmark::State& state, const Speech& speech, bool coarticulation) {
  if (speech.audio.samples.empty() || !fs::is_directory(recognition::AlignOptions{}.model_dir)) {
    state.SkipWithError("recording or pocketsphinx model absent");
    return;
  }
  const double fps = 25.0;
  const int frames = common::frameCount(speech.audio.duration_s(), fps);
  sm::PhoneticOptions options;
  options.coarticulation = coarticulation;
  for (auto _ : state) {
    recognition::Alignment al = aligner().align(speech.audio.samples, speech.audio.rate_hz, speech.transcript);
    sm::TrackSet keys = sm::phoneticTracks(al.phones, sm::defaultVisemeTable(), fps, frames, options);
    benchmark::DoNotOptimize(sm::sampleTracks(keys, fps, frames, "phonetic"));
  }
  state.counters["audio_s"] = speech.audio.duration_s();
  state.counters["realtime"] = benchmark::Counter(speech.audio.duration_s() * double(state.iterations()),
                                                  benchmark::Counter::kIsRate);
}

void BM_PhoneticGrid(benchmark::State& state) {
  static const Speech speech = gridClip();
  phoneticPath(state, speech, state.range(0) != 0);
}
BENCHMARK(BM_PhoneticGrid)->Arg(0)->Arg(1)->ArgName("coarticulation")->Unit(benchmark::kMillisecond);

void BM_PhoneticTestdata(benchmark::State& state) {
  static const Speech speech = testdataRecording();
  phoneticPath(state, speech, state.range(0) != 0);
}
BENCHMARK(BM_PhoneticTestdata)->Arg(0)->Arg(1)->ArgName("coarticulation")->Unit(benchmark::kMillisecond);

// Loading the acoustic model and dictionary: paid once per run of `sync`.
void BM_AlignerLoad(benchmark::State& state) {
  if (!fs::is_directory(recognition::AlignOptions{}.model_dir)) {
    state.SkipWithError("pocketsphinx model absent");
    return;
  }
  for (auto _ : state) recognition::Aligner load;
}
BENCHMARK(BM_AlignerLoad)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
