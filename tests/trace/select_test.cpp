// Key selection: every N frames, and at accents plus the opening extremes between them.
#include "trace/trace.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace trace = phonoscope::trace;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// A syllable rhythm: the mouth opens and closes every `period` frames, opening peaks
// (the vowels) at t = period/2 + k * period.
std::vector<double> syllables(int frames, int period) {
  std::vector<double> v(frames);
  for (int t = 0; t < frames; ++t) v[t] = 5 + 5 * std::sin(2 * M_PI * (t - period / 4.0) / period);
  return v;
}

void expectSpacing(const std::vector<int>& keys, int min_gap, int max_gap, const std::vector<double>& opening) {
  ASSERT_FALSE(keys.empty());
  EXPECT_TRUE(std::is_sorted(keys.begin(), keys.end()));
  for (size_t i = 1; i < keys.size(); ++i) {
    EXPECT_GE(keys[i] - keys[i - 1], min_gap) << keys[i];
    EXPECT_LE(keys[i] - keys[i - 1], max_gap) << keys[i];
  }
  for (int k : keys) EXPECT_TRUE(std::isfinite(opening[k])) << "key on a frame without a face: " << k;
}

}  // namespace

TEST(KeysEvery, EveryNthFaceFrameAndTheLast) {
  std::vector<double> opening(23, 1.0);
  opening[0] = opening[10] = kNaN;
  std::vector<int> keys = trace::keysEvery(opening, 5);
  EXPECT_EQ(keys, (std::vector<int>{1, 6, 11, 16, 21, 22}));  // slot 11 stands in for 10
  EXPECT_THROW(trace::keysEvery(opening, 0), std::invalid_argument);
}

TEST(KeysAtAccents, AccentsAndTheClosuresBetweenThem) {
  const int period = 10;
  std::vector<double> opening = syllables(100, period);
  std::vector<int> accents;
  for (int t = period / 2; t < 100; t += period) accents.push_back(t);
  std::vector<int> keys = trace::keysAtAccents(accents, opening);
  for (int a : accents) EXPECT_TRUE(std::count(keys.begin(), keys.end(), a)) << "accent " << a;
  for (int closure = period; closure < 100; closure += period)  // the minima between accents
    EXPECT_TRUE(std::count(keys.begin(), keys.end(), closure)) << "closure " << closure;
  EXPECT_EQ(keys.front(), 0);
  EXPECT_EQ(keys.back(), 99);
  expectSpacing(keys, 3, 8, opening);
}

TEST(KeysAtAccents, SpacingHoldsWithoutAccentsAndAroundMissingFaces) {
  std::vector<double> opening(60, 2.0);  // a still mouth, no accents: only the gap rule
  for (int t = 30; t < 33; ++t) opening[t] = kNaN;
  std::vector<int> keys = trace::keysAtAccents({}, opening);
  for (int k : keys) EXPECT_TRUE(std::isfinite(opening[k]));
  for (size_t i = 1; i < keys.size(); ++i) {
    EXPECT_GE(keys[i] - keys[i - 1], 3);
    EXPECT_LE(keys[i] - keys[i - 1], 8);
  }
  EXPECT_EQ(keys.front(), 0);
  EXPECT_EQ(keys.back(), 59);
}

TEST(KeysAtAccents, CrowdedAccentsKeepTheMinimumGap) {
  std::vector<double> opening = syllables(40, 10);
  std::vector<int> keys = trace::keysAtAccents({5, 6, 7, 15, 16}, opening);
  const trace::KeySelectionOptions defaults;
  expectSpacing(keys, defaults.min_gap, defaults.max_gap, opening);
  EXPECT_TRUE(std::count(keys.begin(), keys.end(), 5));
  EXPECT_TRUE(std::count(keys.begin(), keys.end(), 15));
}

TEST(KeysAtAccents, NoFaceNoKeys) {
  EXPECT_TRUE(trace::keysAtAccents({3}, std::vector<double>(10, kNaN)).empty());
}
