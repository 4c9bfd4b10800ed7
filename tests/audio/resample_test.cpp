// Resampling against sines: frequencies kept, nothing aliased above the new Nyquist.
#include "audio/audio.h"
#include "signals.h"

#include <gtest/gtest.h>

namespace phonoscope::audio {
namespace {

using namespace test;

Audio tone(double hz, double rate_hz, double amplitude = 0.5) {
  return {sine(hz, rate_hz, 2.0, amplitude), rate_hz};
}

TEST(Resample, KeepsFrequencyAndAmplitudeBelowNyquist) {
  for (auto [from, to, hz] : {std::tuple{44100.0, 16000.0, 1000.0},
                              {48000.0, 16000.0, 3000.0},
                              {8000.0, 16000.0, 1000.0},
                              {22050.0, 16000.0, 5000.0}}) {
    SCOPED_TRACE(std::to_string(from) + " -> " + std::to_string(to) + " at " + std::to_string(hz));
    Audio out = resample(tone(hz, from), to);
    EXPECT_EQ(out.rate_hz, to);
    EXPECT_NEAR(double(out.samples.size()), 2.0 * to, 1.0);
    EXPECT_NEAR(amplitudeAt(out, hz), 0.5, 0.005);
    EXPECT_NEAR(rms(out), 0.5 / std::sqrt(2.0), 0.005);  // all the energy is in that tone
    EXPECT_LT(amplitudeAt(out, hz * 1.05), 0.005);       // and not smeared beside it
  }
}

// A sound too short to give one sample at the new rate gives none (soxr was handed an
// empty output and read through a null pointer: the fuzzer's crash, a WAV of 2 samples at
// 65536 Hz).
TEST(Resample, ASoundTooShortForOneSampleGivesNone) {
  const Audio out = resample({{0.1f, -0.1f}, 65536}, 16000);
  EXPECT_EQ(out.rate_hz, 16000);
  EXPECT_TRUE(out.samples.empty());
  EXPECT_EQ(resample({{0.1f, -0.1f, 0.2f, 0.f, 0.1f}, 65536}, 16000).samples.size(), 1u);
}

TEST(Resample, RemovesContentAboveTheNewNyquistInsteadOfAliasing) {
  // 10 kHz at 44.1 kHz would fold to 6 kHz at 16 kHz if samples were just dropped.
  Audio out = resample(tone(10000, 44100), 16000);
  EXPECT_LT(amplitudeAt(out, 6000), 1e-3);
  EXPECT_LT(rms(out), 1e-3);
  // Upsampling adds no images above the old Nyquist (8 kHz -> 16 kHz: a 1 kHz tone has
  // no 7 kHz mirror).
  Audio up = resample(tone(1000, 8000), 16000);
  EXPECT_LT(amplitudeAt(up, 7000), 1e-3);
}

TEST(Resample, SameRateIsACopyAndBadRatesAreRefused) {
  Audio in = tone(440, 16000);
  EXPECT_EQ(resample(in, 16000).samples, in.samples);
  EXPECT_THROW(resample(in, 0), std::invalid_argument);
  EXPECT_THROW(resample(Audio{in.samples, 0}, 16000), std::invalid_argument);
}

}  // namespace
}  // namespace phonoscope::audio
