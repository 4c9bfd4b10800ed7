// The tracks model: both JSON shapes read into one, interpolation in time, resampling,
// and the errors of bad files.
#include "speechmap/tracks.h"

#include <gtest/gtest.h>

using namespace phonoscope::speechmap;

TEST(Tracks, ReadsPerFrameObjects) {
  FrameTracks t =
      parseFrameTracks(R"({"fps":25,"frames":[{"jaw":0.1},{"jaw":0.3,"risorius_l":0.5,"viseme":"open"}]})", "t.json");
  EXPECT_EQ(t.fps, 25);
  ASSERT_EQ(t.frame_count, 2);
  EXPECT_EQ(t.tracks.at("jaw")[0], 0.1);
  EXPECT_EQ(t.tracks.at("risorius_l")[0], 0.0);  // absent from a frame: at rest there
  EXPECT_EQ(t.tracks.at("risorius_l")[1], 0.5);
  EXPECT_EQ(t.visemes, (std::vector<std::string>{"", "open"}));
}

TEST(Tracks, ReadsPerParameterArrays) {
  FrameTracks t = parseFrameTracks(
      R"({"fps":24,"frame_count":3,"method":"phonetic","tracks":{"jaw":[0,0.5,1],"orbicularis_oris":[0.2,0.2,0]}})",
      "t.json");
  EXPECT_EQ(t.fps, 24);
  EXPECT_EQ(t.method, "phonetic");
  ASSERT_EQ(t.frame_count, 3);
  EXPECT_EQ(snapshot(t, 1).at("jaw"), 0.5);
  EXPECT_EQ(snapshot(t, 7).at("orbicularis_oris"), 0.0);  // clamped to the last frame
}

TEST(Tracks, RoundTripsThroughItsText) {
  FrameTracks t{25, 2, "fitted", {{"jaw", {0.1234567, 0.5}}}, {"rest", "open"}, {}, {}};
  FrameTracks back = parseFrameTracks(formatFrameTracks(t), "t");
  EXPECT_EQ(back.method, "fitted");
  EXPECT_EQ(back.tracks.at("jaw"), (std::vector<double>{0.123457, 0.5}));  // 1e-6 precision
  EXPECT_EQ(back.visemes, t.visemes);
}

TEST(Tracks, InterpolatesLinearlyAndHoldsTheEnds) {
  FrameTracks t = parseFrameTracks(R"({"fps":10,"frames":[{"jaw":0.0},{"jaw":1.0,"risorius_r":0.4}]})", "t");
  EXPECT_DOUBLE_EQ(poseAt(t, 0.025).at("jaw"), 0.25);
  EXPECT_DOUBLE_EQ(poseAt(t, 0.05).at("risorius_r"), 0.2);
  EXPECT_DOUBLE_EQ(poseAt(t, -1).at("jaw"), 0.0);
  EXPECT_DOUBLE_EQ(poseAt(t, 5).at("jaw"), 1.0);
}

TEST(Tracks, ResamplesKeepingTheDurationAndTheVisemes) {
  FrameTracks t{25, 5, "phonetic", {{"jaw", {0, 0.25, 0.5, 0.75, 1}}}, {"a", "b", "c", "d", "e"}, {}, {}};
  FrameTracks r = resample(t, 50);
  ASSERT_EQ(r.frame_count, 10);
  EXPECT_DOUBLE_EQ(r.tracks.at("jaw")[3], 0.375);  // 1.5 source frames in
  EXPECT_DOUBLE_EQ(r.tracks.at("jaw")[9], 1.0);    // held past the last source frame
  EXPECT_EQ(r.visemes[3], "b");                    // the nearest earlier frame's
}

TEST(Tracks, BadFilesNameTheFileAndTheProblem) {
  auto message = [](const std::string& text) {
    try {
      parseFrameTracks(text, "bad.json");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("{"), "bad.json: not a JSON tracks file");
  EXPECT_EQ(message(R"({"frames":[{}]})"), "bad.json: 'fps' must be a positive number");
  EXPECT_EQ(message(R"({"fps":25})"), "bad.json: neither 'tracks' nor 'frames' found (not a tracks file)");
  EXPECT_EQ(message(R"({"fps":25,"frames":[{"jaw":"open"}]})"), "bad.json: track 'jaw' frame 0: not a finite number");
  EXPECT_EQ(message(R"({"fps":25,"frames":[{"jaw":1.5}]})"), "bad.json: track 'jaw' frame 0: tension outside 0..1");
  EXPECT_EQ(message(R"({"fps":25,"frame_count":2,"tracks":{"jaw":[0]}})"),
            "bad.json: track 'jaw' must hold frame_count (2) values");
  EXPECT_EQ(message(R"({"fps":25,"frame_count":200000000,"tracks":{}})"),
            "bad.json: 200000000 frames, more than 1000000, the limit of a clip or track");
  EXPECT_EQ(message(R"({"fps":25,"frames":[{"viseme":"a\tb"}]})"),
            "bad.json: viseme label 'a\tb' holds a control character");
  EXPECT_THROW(readFrameTracks("/nonexistent/tracks.json"), std::runtime_error);
}
