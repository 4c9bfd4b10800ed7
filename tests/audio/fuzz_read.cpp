// libFuzzer target for the sound-file reader: any bytes either read as sane audio that
// analyses, or are refused with std::runtime_error. Built only with Clang:
//   CXX=clang++ CXXFLAGS=-fsanitize=fuzzer-no-link,address,undefined \
//     cmake -S . -B build-fuzz && cmake --build build-fuzz --target fuzz_read_audio
//   build-fuzz/tests/audio/fuzz_read_audio -max_total_time=300 CORPUS_DIR
#include "audio/audio.h"

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace phonoscope::audio;
  static const std::string path = "/tmp/phonoscope_fuzz_" + std::to_string(::getpid()) + ".snd";
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), size);
  ReadOptions options;
  if (size > 0 && data[0] == 0xff) options.raw_rate_hz = 16000;  // also fuzz the raw path
  Audio audio;
  try {
    audio = readAudio(path, options);
  } catch (const std::runtime_error&) {
    return 0;
  }
  if (audio.samples.empty() || audio.rate_hz < 1000) std::abort();
  for (float x : audio.samples)
    if (!std::isfinite(x)) std::abort();
  analyse(audio, 25);
  return 0;
}
