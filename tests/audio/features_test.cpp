// Short-time features against signals whose level, spectrum and periodicity are known.
#include "audio/detail/features.h"
#include "signals.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace phonoscope::audio {
namespace {

using namespace test;

constexpr double kRate = 16000;

double meanOver(const std::vector<float>& v, const Features& f, double from_s, double to_s) {
  double sum = 0;
  int n = 0;
  for (size_t i = 0; i < v.size(); ++i)
    if (f.time_s(i) >= from_s && f.time_s(i) <= to_s) sum += v[i], ++n;
  return sum / n;
}

TEST(AudioFeatures, FramesEveryHop) {
  Features f = shortTimeFeatures({std::vector<float>(16000, 0.0f), kRate}, {});
  EXPECT_DOUBLE_EQ(f.hop_s, 0.01);
  EXPECT_EQ(f.size(), 101u);  // centres at 0, 10, ..., 1000 ms
  EXPECT_EQ(f.vowel_db.size(), f.size());
  EXPECT_EQ(f.flux.size(), f.size());
  EXPECT_EQ(f.periodicity.size(), f.size());
}

TEST(AudioFeatures, BandLevelsOfSines) {
  // A full-scale sine has mean power 1/2: -3 dB.
  Features low = shortTimeFeatures({sine(1000, kRate, 1.0, 1.0), kRate}, {});
  EXPECT_NEAR(meanOver(low.speech_db, low, 0.2, 0.8), -3.0, 0.3);
  EXPECT_NEAR(meanOver(low.vowel_db, low, 0.2, 0.8), -3.0, 0.3);
  // 5 kHz is speech but outside the formant band (300-2500 Hz); -20 dB at 0.1 amplitude.
  Features high = shortTimeFeatures({sine(5000, kRate, 1.0, 0.1), kRate}, {});
  EXPECT_NEAR(meanOver(high.speech_db, high, 0.2, 0.8), -23.0, 0.3);
  EXPECT_LT(meanOver(high.vowel_db, high, 0.2, 0.8), -70.0);
}

TEST(AudioFeatures, PeriodicityHighForAVoiceLikeBuzzLowForNoise) {
  std::vector<float> buzz(16000, 0.0f);
  for (int k = 1; k <= 25; ++k) {  // 120 Hz and harmonics, falling 6 dB an octave
    std::vector<float> h = sine(120.0 * k, kRate, 1.0, 0.3 / k);
    for (size_t i = 0; i < buzz.size(); ++i) buzz[i] += h[i];
  }
  Features voiced = shortTimeFeatures({buzz, kRate}, {});
  EXPECT_GT(meanOver(voiced.periodicity, voiced, 0.1, 0.9), 0.95);

  std::mt19937 random(3);
  std::normal_distribution<float> gauss(0, 0.1f);
  std::vector<float> noise(16000);
  for (float& x : noise) x = gauss(random);
  Features unvoiced = shortTimeFeatures({noise, kRate}, {});
  EXPECT_LT(meanOver(unvoiced.periodicity, unvoiced, 0.1, 0.9), 0.35);
}

TEST(AudioFeatures, FluxPeaksAtAnOnset) {
  std::vector<float> x(16000, 0.0f);
  std::vector<float> tone = sine(800, kRate, 0.5, 0.5);
  std::copy(tone.begin(), tone.end(), x.begin() + 8000);  // starts at 0.5 s
  Features f = shortTimeFeatures({x, kRate}, {});
  size_t peak = std::max_element(f.flux.begin(), f.flux.end()) - f.flux.begin();
  EXPECT_NEAR(f.time_s(peak), 0.5, 0.02);
  EXPECT_LT(meanOver(f.flux, f, 0.6, 0.9), 0.1);  // a steady tone does not change
}

}  // namespace
}  // namespace phonoscope::audio
