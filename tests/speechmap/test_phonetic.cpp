// Phonetic keys: presets keyed at the phones, the animator rules (closed mouth held two
// frames, lead, articulation scale), pauses at rest, and the Cohen & Massaro blend.
#include "speechmap/phonetic.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sm = phonoscope::speechmap;

namespace {
const double kFps = 25.0;
const sm::VisemeTable& table() { return sm::defaultVisemeTable(); }
double preset(const char* cls, const char* parameter) { return table().preset(cls).at(parameter); }

// "mama" with a 20 ms /m/ (shorter than a frame) between long open vowels, then a pause
// and "ee", inside 2 s of sound.
std::vector<sm::PhoneInterval> mamaEe() {
  return {{0.30, 0.32, "M", "mama"}, {0.32, 0.60, "AA1", "mama"}, {0.60, 0.62, "M", "mama"},
          {0.62, 0.90, "AA0", "mama"}, {1.40, 1.70, "IY1", "ee"}};
}
int frames() { return 50; }
}  // namespace

TEST(PhoneticKeys, VowelsReachTheirPresetAtTheirLedCentre) {
  sm::TrackSet tracks = sm::phoneticTracks(mamaEe(), table(), kFps, frames());
  ASSERT_TRUE(tracks.count("jaw"));
  // AA1 centre 0.46 s = frame 11.5 -> led by one frame: lround(10.5) = 11
  EXPECT_NEAR(tracks["jaw"].evaluate(11), preset("open", "jaw"), 1e-12);
  // IY1 centre 1.55 s = frame 38.75 -> 37.75 -> 38
  EXPECT_NEAR(tracks["risorius_l"].evaluate(38), preset("spread", "risorius_l"), 1e-12);
  EXPECT_NEAR(tracks["jaw"].evaluate(38), preset("spread", "jaw"), 1e-12);
  EXPECT_EQ(tracks.size(), table().parameters.size());
}

TEST(PhoneticKeys, ClosedMouthIsHeldAtLeastTwoFrames) {
  for (int minimum : {2, 3}) {
    sm::PhoneticOptions o;
    o.min_closed_frames = minimum;
    sm::TrackSet tracks = sm::phoneticTracks(mamaEe(), table(), kFps, frames(), o);
    // Second /m/ at 0.60 s = frame 15, led: 14; held through 14 + minimum - 1.
    for (int f = 14; f < 14 + minimum; ++f) {
      EXPECT_EQ(tracks["jaw"].evaluate(f), preset("closed", "jaw")) << "frame " << f;
      EXPECT_EQ(tracks["orbicularis_oris"].evaluate(f), preset("closed", "orbicularis_oris"));
    }
    EXPECT_GT(tracks["jaw"].evaluate(14 + minimum + 0.5), 0.0) << "opens after the hold";
  }
}

TEST(PhoneticKeys, LeadShiftsTheTracksEarlier) {
  sm::PhoneticOptions none, two;
  none.lead_frames = 0;
  two.lead_frames = 2;
  sm::TrackSet a = sm::phoneticTracks(mamaEe(), table(), kFps, frames(), none);
  sm::TrackSet b = sm::phoneticTracks(mamaEe(), table(), kFps, frames(), two);
  for (int f = 2; f < frames() - 3; ++f)
    for (const char* p : {"jaw", "risorius_l", "orbicularis_oris"})
      EXPECT_NEAR(b[p].evaluate(f - 2), a[p].evaluate(f), 1e-12) << p << " frame " << f;
}

TEST(PhoneticKeys, ArticulationScalesTowardRest) {
  sm::PhoneticOptions half;
  half.articulation = 0.5;
  sm::TrackSet full = sm::phoneticTracks(mamaEe(), table(), kFps, frames());
  sm::TrackSet scaled = sm::phoneticTracks(mamaEe(), table(), kFps, frames(), half);
  for (const auto& [p, track] : full)
    for (double f = 0; f < frames(); f += 0.5)
      EXPECT_NEAR(scaled[p].evaluate(f), 0.5 * track.evaluate(f), 1e-12) << p << " " << f;
}

TEST(PhoneticKeys, PausesAndEdgesAreAtRest) {
  sm::TrackSet tracks = sm::phoneticTracks(mamaEe(), table(), kFps, frames());
  for (const auto& [p, track] : tracks) {
    EXPECT_EQ(track.evaluate(0), 0.0) << p;
    EXPECT_EQ(track.evaluate(28), 0.0) << p << " in the pause 0.90-1.40 s";
    EXPECT_EQ(track.evaluate(frames() - 1), 0.0) << p;
  }
}

TEST(PhoneticKeys, ClosureWinsAFrameSharedWithAVowel) {
  // A 40 ms vowel, then a shorter /b/ whose first led frame is the vowel's key frame.
  std::vector<sm::PhoneInterval> phones{{0.404, 0.444, "AA1", ""}, {0.444, 0.464, "B", ""},
                                        {0.464, 0.80, "IY1", ""}};
  sm::TrackSet tracks = sm::phoneticTracks(phones, table(), kFps, 30);
  // AA1 centre 0.424 s -> frame 10.6 - 1 -> 10; B from 0.444 s -> 11.1 - 1 -> 10, held to 11.
  EXPECT_EQ(tracks["jaw"].evaluate(10), 0.0);
  EXPECT_EQ(tracks["jaw"].evaluate(11), 0.0);
  EXPECT_GT(tracks["jaw"].evaluate(9), 0.0) << "opens for the vowel before";
}

TEST(PhoneticKeys, UnknownPhoneIsNamed) {
  std::vector<sm::PhoneInterval> phones{{0.1, 0.2, "QX", ""}};
  try {
    sm::phoneticTracks(phones, table(), kFps, 10);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "phone 'QX' (at 0.100 s) is not in the viseme table");
  }
}

TEST(Coarticulation, MatchesTheDominanceFormula) {
  // Two segments only (no rest): a /UW/ then an /AA/ that fill the track exactly.
  std::vector<sm::PhoneInterval> phones{{0.0, 0.4, "UW1", ""}, {0.4, 0.8, "AA1", ""}};
  sm::PhoneticOptions o;
  o.coarticulation = true;
  o.lead_frames = 0;
  sm::TrackSet tracks = sm::phoneticTracks(phones, table(), kFps, 20, o);
  const double aU = table().classes.at("rounded").dominance;
  const double aA = table().classes.at("open").dominance;
  for (int f = 0; f < 20; ++f) {
    const double t = f / kFps;
    auto d = [&](double alpha, double centre) {
      const double tau = t - centre;
      return alpha * std::exp(-(tau < 0 ? o.anticipation_per_s : o.carryover_per_s) * std::fabs(tau));
    };
    const double dU = d(aU, 0.2), dA = d(aA, 0.6);
    for (const char* p : {"jaw", "orbicularis_oris", "zygomatic_major_l"}) {
      const double expected = (dU * preset("rounded", p) + dA * preset("open", p)) / (dU + dA);
      EXPECT_NEAR(tracks[p].evaluate(f), expected, 1e-12) << p << " frame " << f;
    }
  }
}

TEST(Coarticulation, StaysBetweenTargetsAndKeepsClosures) {
  sm::PhoneticOptions o;
  o.coarticulation = true;
  sm::TrackSet tracks = sm::phoneticTracks(mamaEe(), table(), kFps, frames(), o);
  double lowest = 1, highest = 0;
  for (const auto& [name, cls] : table().classes) {
    lowest = std::min(lowest, table().preset(name).at("jaw"));
    highest = std::max(highest, table().preset(name).at("jaw"));
  }
  for (int f = 0; f < frames(); ++f) {
    EXPECT_GE(tracks["jaw"].evaluate(f), lowest - 1e-12);
    EXPECT_LE(tracks["jaw"].evaluate(f), highest + 1e-12);
  }
  EXPECT_EQ(tracks["jaw"].evaluate(14), 0.0);
  EXPECT_EQ(tracks["jaw"].evaluate(15), 0.0);
  // The blend under-shoots plain keys (coarticulation smooths the extremes).
  sm::TrackSet plain = sm::phoneticTracks(mamaEe(), table(), kFps, frames());
  EXPECT_LT(tracks["jaw"].evaluate(11), plain["jaw"].evaluate(11));
  EXPECT_GT(tracks["jaw"].evaluate(11), 0.5 * plain["jaw"].evaluate(11));
}

TEST(PhoneticSheet, PhonesWordsVisemesAndKeys) {
  sm::TrackSet tracks = sm::phoneticTracks(mamaEe(), table(), kFps, frames());
  sm::ExposureSheet sheet = sm::phoneticExposureSheet(mamaEe(), table(), kFps, frames(), tracks);
  ASSERT_EQ(sheet.rows.size(), 50u);
  EXPECT_EQ(sheet.rows[7].phoneme, "M");    // 0.30 s
  EXPECT_EQ(sheet.rows[7].word, "mama");
  EXPECT_EQ(sheet.rows[8].phoneme, "AA1");  // 0.32 s
  EXPECT_EQ(sheet.rows[8].word, "");
  EXPECT_EQ(sheet.rows[35].word, "ee");
  EXPECT_EQ(sheet.rows[10].viseme, "open");
  EXPECT_EQ(sheet.rows[28].viseme, "rest");
  EXPECT_TRUE(sheet.rows[11].key);
  EXPECT_FALSE(sheet.rows[12].key);
}
