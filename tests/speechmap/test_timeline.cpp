// Timelines: the A.1 interpolation modes against their formulas, tracks, parameter phase
// files (round trip, snapshot = per-track evaluation), per-frame tracks files.
#include "speechmap/speechmap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace sm = phonoscope::speechmap;
using sm::Ease;

namespace {
const double kPi = std::acos(-1.0);
const Ease kAllEases[] = {Ease::Linear, Ease::EaseIn, Ease::EaseOut, Ease::EaseInOut};

std::filesystem::path scratchDir() {
  auto dir = std::filesystem::temp_directory_path() /
             ("phonoscope_speechmap_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}
}  // namespace

TEST(Ease, MatchesThesisFormulas) {
  for (double t = 0; t <= 1.0; t += 0.05) {
    EXPECT_NEAR(sm::easeWeight(Ease::Linear, t), t, 1e-12);
    EXPECT_NEAR(sm::easeWeight(Ease::EaseIn, t), 1 - std::cos(kPi * t / 2), 1e-12);
    EXPECT_NEAR(sm::easeWeight(Ease::EaseOut, t), std::sin(kPi * t / 2), 1e-12);
    EXPECT_NEAR(sm::easeWeight(Ease::EaseInOut, t), (1 - std::cos(kPi * t)) / 2, 1e-12);
  }
}

TEST(Ease, EndpointsSlopesAndSymmetry) {
  const double h = 1e-5;
  for (Ease e : kAllEases) {
    EXPECT_DOUBLE_EQ(sm::easeWeight(e, 0.0), 0.0);
    EXPECT_NEAR(sm::easeWeight(e, 1.0), 1.0, 1e-12);
    EXPECT_DOUBLE_EQ(sm::easeWeight(e, -0.5), 0.0) << "clamped below";
    EXPECT_NEAR(sm::easeWeight(e, 1.5), 1.0, 1e-12) << "clamped above";
    for (double t = 0; t < 1.0; t += 0.01)
      EXPECT_LE(sm::easeWeight(e, t), sm::easeWeight(e, t + 0.01) + 1e-15) << "monotonic";
  }
  // Ease-in starts at rest, ease-out arrives at rest, ease-in-out does both.
  EXPECT_NEAR(sm::easeWeight(Ease::EaseIn, h) / h, 0.0, 1e-4);
  EXPECT_NEAR((1 - sm::easeWeight(Ease::EaseOut, 1 - h)) / h, 0.0, 1e-4);
  EXPECT_NEAR(sm::easeWeight(Ease::EaseInOut, h) / h, 0.0, 1e-4);
  EXPECT_NEAR((1 - sm::easeWeight(Ease::EaseInOut, 1 - h)) / h, 0.0, 1e-4);
  for (double t = 0; t <= 1.0; t += 0.1)
    EXPECT_NEAR(sm::easeWeight(Ease::EaseInOut, t) + sm::easeWeight(Ease::EaseInOut, 1 - t), 1.0,
                1e-12);
}

TEST(Ease, NamesRoundTripAndUnknownIsRejected) {
  for (Ease e : kAllEases) EXPECT_EQ(sm::parseEase(sm::easeName(e)), e);
  EXPECT_THROW(sm::parseEase("bounce"), std::invalid_argument);
}

// Thesis A.1's example: 0 to 24 over 12 frames, each selection.
TEST(TensionTrack, InterpolatesThesisExample) {
  for (Ease e : kAllEases) {
    sm::TensionTrack track;
    track.add({0, 0.0, Ease::Linear});
    track.add({12, 24.0, e});
    for (double f = 0; f <= 12; f += 0.25)
      EXPECT_NEAR(track.evaluate(f), 24.0 * sm::easeWeight(e, f / 12.0), 1e-12) << f;
  }
  sm::TensionTrack track;
  track.add({0, 0.0});
  track.add({12, 24.0});
  EXPECT_NEAR(track.evaluate(6), 12.0, 1e-12);
}

TEST(TensionTrack, HoldsOutsideKeysAndKeepsKeysOrdered) {
  sm::TensionTrack track;
  EXPECT_EQ(track.evaluate(3), 0.0) << "empty track is at rest";
  track.add({10, 0.5});
  track.add({4, 0.2});
  track.add({7, 0.9, Ease::Linear});
  track.add({7, 0.8, Ease::Linear});  // replaces
  ASSERT_EQ(track.keys.size(), 3u);
  EXPECT_EQ(track.keys[0].frame, 4);
  EXPECT_EQ(track.keys[1].frame, 7);
  EXPECT_EQ(track.keys[1].value, 0.8);
  EXPECT_EQ(track.evaluate(-5), 0.2);
  EXPECT_EQ(track.evaluate(4), 0.2);
  EXPECT_EQ(track.evaluate(7), 0.8);
  EXPECT_NEAR(track.evaluate(5.5), 0.2 + 0.6 * 0.5, 1e-12);  // linear into frame 7
  EXPECT_EQ(track.evaluate(10), 0.5);
  EXPECT_EQ(track.evaluate(99.5), 0.5);
}

namespace {
const char* kPhaseText = R"(# two parameters active at once (thesis Fig. 45)
parameter jaw
0 4 0.35
6 8 0.0 linear   # close quickly
10 20 0.2 ease-out

parameter orbicularis_oris initial 0.1
3 9 0.8 ease-in
9 12 0.25
)";
}

TEST(Phases, EvaluateLikeTheThesisDescribes) {
  sm::PhaseSet set = sm::parsePhases(kPhaseText, "test.phases");
  ASSERT_EQ(set.size(), 2u);
  const sm::PhaseTrack& jaw = set.at("jaw");
  ASSERT_EQ(jaw.phases.size(), 3u);
  EXPECT_EQ(jaw.phases[1].ease, Ease::Linear);
  EXPECT_EQ(jaw.evaluate(0), 0.0);
  EXPECT_NEAR(jaw.evaluate(2), 0.35 * 0.5, 1e-12);  // ease-in-out halfway
  EXPECT_EQ(jaw.evaluate(5), 0.35);                 // held between phases
  EXPECT_NEAR(jaw.evaluate(7), 0.175, 1e-12);       // linear halfway back to 0
  EXPECT_NEAR(jaw.evaluate(15), 0.2 * std::sin(kPi / 4), 1e-12);
  EXPECT_EQ(jaw.evaluate(40), 0.2);
  const sm::PhaseTrack& oo = set.at("orbicularis_oris");
  EXPECT_EQ(oo.evaluate(0), 0.1);
  EXPECT_NEAR(oo.evaluate(6), 0.1 + 0.7 * (1 - std::cos(kPi / 4)), 1e-12);
}

TEST(Phases, FileRoundTrips) {
  sm::PhaseSet set = sm::parsePhases(kPhaseText, "test.phases");
  auto path = (scratchDir() / "round.phases").string();
  std::ofstream(path) << sm::formatPhases(set);
  sm::PhaseSet back = sm::readPhaseFile(path);
  ASSERT_EQ(back.size(), set.size());
  for (const auto& [name, track] : set) {
    const sm::PhaseTrack& other = back.at(name);
    EXPECT_EQ(other.initial, track.initial);
    ASSERT_EQ(other.phases.size(), track.phases.size());
    for (std::size_t i = 0; i < track.phases.size(); ++i) {
      EXPECT_EQ(other.phases[i].start_frame, track.phases[i].start_frame);
      EXPECT_EQ(other.phases[i].finish_frame, track.phases[i].finish_frame);
      EXPECT_EQ(other.phases[i].value, track.phases[i].value);
      EXPECT_EQ(other.phases[i].ease, track.phases[i].ease);
    }
  }
  EXPECT_EQ(sm::formatPhases(back), sm::formatPhases(set));
  std::filesystem::remove(path);
}

TEST(Phases, SnapshotEqualsPerTrackEvaluation) {
  sm::PhaseSet phases = sm::parsePhases(kPhaseText, "test.phases");
  sm::TrackSet tracks;
  for (const auto& [name, p] : phases) tracks[name] = sm::trackFromPhases(p);
  for (double f = -2; f <= 25; f += 0.125) {
    auto fromPhases = sm::snapshot(phases, f);
    auto fromTracks = sm::snapshot(tracks, f);
    ASSERT_EQ(fromPhases.size(), 2u);
    for (const auto& [name, value] : fromPhases) {
      EXPECT_NEAR(value, phases.at(name).evaluate(f), 1e-15);
      EXPECT_NEAR(fromTracks.at(name), value, 1e-12) << name << " at " << f;
    }
  }
}

TEST(Phases, TrackToPhasesKeepsEveryKey) {
  sm::TensionTrack track;
  track.add({2, 0.3, Ease::EaseIn});
  track.add({5, 0.7, Ease::EaseOut});
  track.add({9, 0.7, Ease::Linear});
  track.add({11, 0.1, Ease::EaseInOut});
  sm::PhaseTrack phases = sm::phasesFromTrack(track);
  EXPECT_EQ(phases.initial, 0.3);
  sm::TensionTrack back = sm::trackFromPhases(phases);
  ASSERT_EQ(back.keys.size(), track.keys.size());
  for (std::size_t i = 1; i < track.keys.size(); ++i) {
    EXPECT_EQ(back.keys[i].frame, track.keys[i].frame);
    EXPECT_EQ(back.keys[i].value, track.keys[i].value);
    EXPECT_EQ(back.keys[i].ease, track.keys[i].ease);
  }
  for (double f = 0; f < 14; f += 0.5) EXPECT_NEAR(phases.evaluate(f), track.evaluate(f), 1e-12);
}

TEST(Phases, BadFilesNameFileAndLine) {
  auto message = [](const std::string& text) {
    try {
      sm::parsePhases(text, "bad.phases");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("parameter jaw\n0 5 0.3\n4 8 0.1\n"),
            "bad.phases:3: phase starts before the previous phase finishes");
  EXPECT_EQ(message("parameter jaw\n5 5 0.3\n"),
            "bad.phases:2: finish frame must be after the start frame");
  EXPECT_EQ(message("parameter jaw\n-2 5 0.3\n"), "bad.phases:2: negative start frame");
  EXPECT_EQ(message("\n0 5 0.3\n"), "bad.phases:2: phase before any 'parameter' line");
  EXPECT_NE(message("parameter jaw\n0 5 0.3 wobble\n").find("bad.phases:2: unknown ease"),
            std::string::npos);
  EXPECT_EQ(message("parameter jaw\n0 5 nan\n"), "bad.phases:2: bad number 'nan'");
  EXPECT_EQ(message("parameter jaw\n0 2.5 0.3\n"),
            "bad.phases:2: frame '2.5' is not a whole number");
  EXPECT_EQ(message("parameter jaw\nparameter jaw\n"), "bad.phases:2: parameter 'jaw' repeated");
  EXPECT_THROW(sm::readPhaseFile("/nonexistent/x.phases"), std::runtime_error);
}

TEST(ExposureSheet, OneRowPerFrameWithMarks) {
  sm::ExposureSheet sheet = sm::blankExposureSheet(24.0, 3);
  sheet.rows[1].accent = 0.75;
  sheet.rows[1].phoneme = "B IH";
  sheet.rows[1].viseme = "closed";
  sheet.rows[1].key = true;
  sheet.rows[1].word = "bin";
  std::string tsv = sm::exposureSheetTsv(sheet);
  EXPECT_EQ(tsv,
            "frame\ttime_s\taccent\tphoneme\tviseme\tkey\tword\n"
            "0\t0.0000\t\t\t\t\t\n"
            "1\t0.0417\t0.750\tB IH\tclosed\tK\tbin\n"
            "2\t0.0833\t\t\t\t\t\n");
}
