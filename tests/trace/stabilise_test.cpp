// The temporal stabiliser against its properties: jitter averaged away on a still point,
// no lag and no smear at fast closures, no smoothing across frames without a face.
#include "trace/trace.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

namespace trace = phonoscope::trace;

namespace {

double rms(const std::vector<double>& v, double about) {
  double s = 0;
  for (double x : v) s += (x - about) * (x - about);
  return std::sqrt(s / v.size());
}

constexpr double kEyeDistance = 66;  // pixels, as on the GRID clips

}  // namespace

TEST(Stabilise, StillPointJitterIsAveragedAway) {
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0, 0.5);
  std::vector<double> track(200);
  for (double& x : track) x = 120 + noise(rng);
  std::vector<double> out = trace::stabiliseTrack(track, kEyeDistance);
  double before = rms(track, 120), after = rms(out, 120);
  EXPECT_LT(after, 0.6 * before);
  EXPECT_LT(after, 0.3);  // pixels: well under one
}

TEST(Stabilise, StepClosureKeepsItsFrame) {
  // The lip jumps 8 px between frames 20 and 21 (a fast closure), with jitter around it.
  std::mt19937 rng(2);
  std::normal_distribution<double> noise(0, 0.3);
  std::vector<double> track(40);
  for (int t = 0; t < 40; ++t) track[t] = (t <= 20 ? 200.0 : 192.0) + noise(rng);
  std::vector<double> out = trace::stabiliseTrack(track, kEyeDistance);
  EXPECT_NEAR(out[20], 200, 0.5);  // no smear ahead of the closure
  EXPECT_NEAR(out[21], 192, 0.5);  // no lag after it
}

TEST(Stabilise, FastClosureCrossesMidwayAtTheSameTime) {
  // A closure over two frames (cosine ease, 10 px): the filtered track must cross the
  // midway value at the same time as the traced one (no lag).
  std::vector<double> track(30);
  for (int t = 0; t < 30; ++t) {
    double s = std::clamp((t - 14.0) / 2.0, 0.0, 1.0);
    track[t] = 210 - 10 * (1 - std::cos(M_PI * s)) / 2;
  }
  std::vector<double> out = trace::stabiliseTrack(track, kEyeDistance);
  auto crossing = [](const std::vector<double>& v) {
    for (size_t t = 1; t < v.size(); ++t)
      if (v[t] <= 205 && v[t - 1] > 205) return t - 1 + (v[t - 1] - 205) / (v[t - 1] - v[t]);
    return -1.0;
  };
  EXPECT_NEAR(crossing(out), crossing(track), 0.25);
  EXPECT_NEAR(out[13], 210, 0.3);
  EXPECT_NEAR(out[17], 200, 0.3);
}

TEST(Stabilise, NeverAcrossFramesWithoutAFace) {
  std::vector<trace::TracedFrame> frames(12);
  for (int t = 0; t < 12; ++t) {
    frames[t].frame = t;
    frames[t].found = t != 6;
    for (int i = 0; i < 68; ++i) frames[t].points[i] = {100.0 + i + (t > 6 ? 0.8 : 0.0), 50.0 + i};
    frames[t].points[36] = {80, 50};  // eyes 66 px apart
    frames[t].points[45] = {146, 50};
  }
  trace::stabilise(frames);
  EXPECT_DOUBLE_EQ(frames[5].points[60].x(), 160.0);  // the jump at the gap stays whole
  EXPECT_DOUBLE_EQ(frames[7].points[60].x(), 160.8);
}
