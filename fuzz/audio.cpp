// The sound file reader (libsndfile's formats, and headerless PCM when the first byte is
// 0xff): any bytes read as finite samples at a sane rate, or are refused. Short sounds are
// analysed too (odd rates, a few samples); the analysis of longer ones, arithmetic on
// finite samples that the audio tests cover, would take 95 % of the time from the reader.
#include "audio/audio.h"
#include "fuzz/fuzz.h"

#include <cmath>

namespace {

void readSound(const std::uint8_t* data, std::size_t size) {
  using namespace phonoscope;
  audio::ReadOptions options;
  if (size > 0 && data[0] == 0xff) options.raw_rate_hz = 16000;
  const audio::Audio sound = audio::readAudio(fuzz::fileWith(data, size, "sound"), options);
  fuzz::require(!sound.samples.empty() && sound.rate_hz >= 1000);
  for (float x : sound.samples) fuzz::require(std::isfinite(x));
  if (sound.samples.size() <= 500) audio::analyse(sound, 25);
}

}  // namespace

PHONOSCOPE_FUZZ_TARGET(readSound)
