// Tension tracks in both JSON shapes, interpolation in time, and their errors.
#include "render/render.h"

#include <gtest/gtest.h>

using namespace phonoscope::render;

TEST(Tracks, ReadsPerFrameObjects) {
  PoseFrames t = parsePoseFrames(R"({"fps":25,"frames":[{"jaw":0.1},{"jaw":0.3,"risorius_l":0.5}]})", "t.json");
  EXPECT_EQ(t.fps, 25);
  ASSERT_EQ(t.frames.size(), 2u);
  EXPECT_EQ(t.frames[0].at("jaw"), 0.1);
  EXPECT_EQ(t.frames[0].count("risorius_l"), 0u);
  EXPECT_EQ(t.frames[1].at("risorius_l"), 0.5);
}

TEST(Tracks, ReadsTheSpeechMapsPerParameterArrays) {
  PoseFrames t = parsePoseFrames(
      R"({"fps":24,"frame_count":3,"method":"phonetic","tracks":{"jaw":[0,0.5,1],"orbicularis_oris":[0.2,0.2,0]}})",
      "t.json");
  EXPECT_EQ(t.fps, 24);
  ASSERT_EQ(t.frames.size(), 3u);
  EXPECT_EQ(t.frames[1].at("jaw"), 0.5);
  EXPECT_EQ(t.frames[2].at("orbicularis_oris"), 0.0);
}

TEST(Tracks, InterpolatesLinearlyAndHoldsTheEnds) {
  PoseFrames t = parsePoseFrames(R"({"fps":10,"frames":[{"jaw":0.0},{"jaw":1.0,"risorius_r":0.4}]})", "t");
  EXPECT_DOUBLE_EQ(poseAt(t, 0.025).at("jaw"), 0.25);
  EXPECT_DOUBLE_EQ(poseAt(t, 0.05).at("risorius_r"), 0.2);  // absent at frame 0: 0 there
  EXPECT_DOUBLE_EQ(poseAt(t, -1).at("jaw"), 0.0);
  EXPECT_DOUBLE_EQ(poseAt(t, 5).at("jaw"), 1.0);
}

TEST(Tracks, BadFilesNameTheFileAndTheProblem) {
  auto message = [](const std::string& text) {
    try {
      parsePoseFrames(text, "bad.json");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("{"), "bad.json: not a JSON tracks file");
  EXPECT_EQ(message(R"({"frames":[{}]})"), "bad.json: 'fps' must be a positive number");
  EXPECT_EQ(message(R"({"fps":25})"), "bad.json: neither 'frames' nor 'tracks' found");
  EXPECT_EQ(message(R"({"fps":25,"frames":[]})"), "bad.json: no frames");
  EXPECT_EQ(message(R"({"fps":25,"frames":[{"jaw":"open"}]})"), "bad.json: frame 0: 'jaw' is not a finite number");
  EXPECT_EQ(message(R"({"fps":25,"frame_count":2,"tracks":{"jaw":[0]}})"),
            "bad.json: track 'jaw' holds 1 values, not 2");
  EXPECT_THROW(readPoseFrames("/nonexistent/tracks.json"), std::runtime_error);
}
