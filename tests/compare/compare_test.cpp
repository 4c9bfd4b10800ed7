// The sync comparison's numbers on series whose answers are known by construction.
#include "compare/compare.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace phonoscope::compare;

namespace {

// A syllable-like opening: |sin| bumps of 10 mm, closed between them.
MouthSeries syllables(int frames, int shift = 0, double scale = 1) {
  MouthSeries s;
  for (int i = 0; i < frames; ++i) {
    double o = 10 * scale * std::max(0.0, std::sin(2 * M_PI * (i - shift) / 12.0));
    s.opening_mm.push_back(o);
    s.width_mm.push_back(50 - 0.5 * o);
  }
  return s;
}

}  // namespace

TEST(CompareSync, IdenticalSeriesScorePerfectly) {
  MouthSeries ref = syllables(100);
  SyncScore s = compareSync(ref, ref, {6, 18, 30});
  EXPECT_NEAR(s.opening_r, 1, 1e-12);
  EXPECT_EQ(s.width_error_pct, 0);
  EXPECT_EQ(s.opening_error_pct, 0);
  EXPECT_EQ(s.best_lag_frames, 0);
  EXPECT_NEAR(s.over_articulation, 1, 1e-12);
  EXPECT_EQ(s.closures, 3);
  EXPECT_EQ(s.closure_hit_rate, 1);
}

TEST(CompareSync, FindsTheLagOfADelayedCandidate) {
  MouthSeries ref = syllables(120);
  EXPECT_EQ(compareSync(syllables(120, 2), ref, {}).best_lag_frames, 2);
  EXPECT_EQ(compareSync(syllables(120, -3), ref, {}).best_lag_frames, -3);
  EXPECT_LT(compareSync(syllables(120, 3), ref, {}).opening_r, 0.9);
}

TEST(CompareSync, OverArticulationIsTheRatioOfMotion) {
  MouthSeries ref = syllables(96);
  SyncScore s = compareSync(syllables(96, 0, 1.5), ref, {});
  EXPECT_NEAR(s.over_articulation, 1.5, 1e-9);
  EXPECT_NEAR(s.opening_r, 1, 1e-12);  // correlation ignores the scale
  // Mean |0.5 x opening| in % of the 50 mm rest width.
  double mean = 0;
  for (double o : ref.opening_mm) mean += 0.5 * o / ref.opening_mm.size();
  EXPECT_NEAR(s.opening_error_pct, 100 * mean / 50, 1e-9);
}

TEST(CompareSync, ClosureHitsNeedAClosedMouthWithinTheTolerance) {
  MouthSeries ref = syllables(60);
  MouthSeries open = ref;
  for (auto& o : open.opening_mm) o += 5;  // never closes
  EXPECT_EQ(compareSync(open, ref, {0, 12, 24}).closure_hit_rate, 0);
  // The actor is closed on frames 6..12 of every 12-frame cycle, a candidate three frames
  // late on frames 9..15: it closes within one frame of a bilabial at 13, not of one at 7.
  SyncScore s = compareSync(syllables(60, 3), ref, {13, 7});
  EXPECT_EQ(s.closures, 2);
  EXPECT_EQ(s.closure_hit_rate, 0.5);
}

TEST(CompareSync, RejectsMismatchedRatesAndTooFewFrames) {
  MouthSeries a = syllables(20), b = syllables(20);
  b.fps = 24;
  EXPECT_THROW(compareSync(a, b, {}), std::invalid_argument);
  EXPECT_THROW(compareSync(syllables(2), syllables(2), {}), std::invalid_argument);
}

TEST(CompareSync, AClosureIsHitWhenTheLipsAreSealedWhateverTheActorsTrace) {
  // The traced actor's lips stop 2 mm apart at the bilabial (frame 12: traced lips never
  // quite meet). A candidate sealed there (0.4 mm, within sealed_mm) hits; one that only
  // comes as near as the actor's trace (1 mm and 2 mm) does not, and a looser rule takes it.
  MouthSeries actor = syllables(24);
  for (auto& o : actor.opening_mm) o += 2;
  MouthSeries sealed = syllables(24), near = syllables(24), traced = actor;
  for (auto& o : sealed.opening_mm) o += 0.4;
  for (auto& o : near.opening_mm) o += 1;
  EXPECT_EQ(compareSync(sealed, actor, {12}).closure_hit_rate, 1);
  EXPECT_EQ(compareSync(near, actor, {12}).closure_hit_rate, 0);
  EXPECT_EQ(compareSync(traced, actor, {12}).closure_hit_rate, 0);
  CompareOptions loose;
  loose.sealed_mm = 1.5;
  EXPECT_EQ(compareSync(near, actor, {12}, loose).closure_hit_rate, 1);
}
