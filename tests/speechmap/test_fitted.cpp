// Muscle-fitted keys into tracks, the audio-visual offset estimate, the audio-only jaw.
#include "speechmap/fitted.h"
#include "error_of.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace sm = phonoscope::speechmap;

namespace {
const char* kFit = R"({"keys":[
  {"frame":0,"time_s":0.0,"tensions":{"jaw":0.0,"orbicularis_oris":0.1},"residual_mm":0.3,"converged":true},
  {"frame":5,"time_s":0.2,"tensions":{"jaw":0.3,"orbicularis_oris":0.2},"residual_mm":0.4,"converged":true},
  {"frame":10,"time_s":0.4,"tensions":{"jaw":0.1,"orbicularis_oris":0.7},"residual_mm":1.1,"converged":false}]})";


// A speech-like opening: bumps of varying height at irregular syllable times.
std::vector<double> syllables(int frames) {
  std::vector<double> v(frames, 0.0);
  const double centres[] = {8, 13, 21, 26, 34, 41, 47, 55, 60, 68};
  const double heights[] = {0.9, 0.4, 0.7, 1.0, 0.3, 0.8, 0.5, 0.9, 0.6, 0.4};
  for (int f = 0; f < frames; ++f)
    for (int i = 0; i < 10; ++i) v[f] += heights[i] * std::exp(-std::pow((f - centres[i]) / 1.8, 2));
  return v;
}
}  // namespace

TEST(FittedKeys, BecomeTensionKeysAtTheirFrames) {
  auto keys = sm::parseFittedKeys(kFit, "fit.json");
  ASSERT_EQ(keys.size(), 3u);
  EXPECT_FALSE(keys[2].converged);
  EXPECT_DOUBLE_EQ(sm::fittedKeysFps(keys), 25.0);
  sm::TrackSet tracks = sm::fittedTracks(keys);
  for (const auto& k : keys)
    for (const auto& [name, v] : k.tensions) EXPECT_DOUBLE_EQ(tracks[name].evaluate(k.frame), v);
  EXPECT_NEAR(tracks["jaw"].evaluate(2.5), 0.15, 1e-12);  // ease-in-out halfway
  sm::TrackSet shifted = sm::fittedTracks(keys, -1);
  EXPECT_EQ(shifted["jaw"].keys.size(), 2u) << "the key pushed before frame 0 is dropped";
  EXPECT_DOUBLE_EQ(shifted["jaw"].evaluate(4), 0.3);
}

TEST(FittedKeys, BadFilesAreNamed) {
  EXPECT_EQ(errorOf([] { sm::parseFittedKeys("{}", "f.json"); }),
            "f.json: not a fit file (expected {\"keys\":[...]})");
  EXPECT_EQ(errorOf([] { sm::parseFittedKeys(R"({"keys":[{"frame":3,"tensions":{}},{"frame":2,"tensions":{}}]})", "f.json"); }),
            "f.json: keys[1]: frame 2 does not follow frame 3");
  EXPECT_EQ(errorOf([] { sm::parseFittedKeys(R"({"keys":[{"frame":3,"tensions":{"jaw":2}}]})", "f.json"); }),
            "f.json: keys[0]: tension 'jaw' must be in 0..1");
  EXPECT_EQ(errorOf([] { sm::parseFittedKeys(R"({"keys":[{"frame":-1,"tensions":{}}]})", "f.json"); }),
            "f.json: keys[0]: 'frame' must be a whole number in 0..999999");
  EXPECT_EQ(errorOf([] { sm::parseFittedKeys(R"({"keys":[{"frame":2147483647,"tensions":{}}]})", "f.json"); }),
            "f.json: keys[0]: 'frame' must be a whole number in 0..999999");
}

TEST(AvOffset, RecoversAKnownShift) {
  const std::vector<double> audio = syllables(75);
  for (int shift : {-3, -1, 0, 2, 4}) {
    std::vector<double> video(75, 0.0);
    for (int f = 0; f < 75; ++f)
      if (f - shift >= 0 && f - shift < 75) video[f] = 0.8 * audio[f - shift] + 0.05;  // video late by shift
    sm::AvOffset o = sm::estimateAvOffset(video, audio, 6);
    EXPECT_EQ(o.lag_frames, shift);
    EXPECT_GT(o.correlation, 0.99);
  }
  EXPECT_EQ(sm::estimateAvOffset(std::vector<double>(75, 0.2), audio, 4).correlation, 0.0)
      << "a still mouth correlates with nothing";
}

TEST(AudioJaw, FollowsTheOpeningAheadOfTheSound) {
  const std::vector<double> opening = syllables(40);
  sm::AudioJawOptions o;
  o.lead_frames = 2;
  o.articulation = 0.5;
  std::vector<double> jaw = sm::audioJaw(opening, o);
  ASSERT_EQ(jaw.size(), opening.size());
  for (std::size_t f = 0; f + 2 < jaw.size(); ++f)
    EXPECT_NEAR(jaw[f], 0.35 * 0.5 * opening[f + 2], 1e-12);
  o.lead_frames = 0.5;
  jaw = sm::audioJaw(opening, o);
  EXPECT_NEAR(jaw[10], 0.175 * 0.5 * (opening[10] + opening[11]), 1e-12);
}
