// Rhubarb mouth shapes from the measured mouth (exporters/mouth_shapes.h): the viseme table's
// preset for each Rhubarb shape (data the classifier did not see) must come back as that
// shape, opening the jaw must open the shape, and cues must tile the frames without flicker.
#include "exporters/mouth_shapes.h"

#include "speechmap/visemes.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

namespace phonoscope::exporters {
namespace {

const face::MouthModel& model() {
  static const face::MouthModel m(face::defaultRig());
  return m;
}

char shapeOf(const face::Pose& pose) {
  return classifyMouth(face::measureMouth(model(), pose), model().restWidth());
}

face::Pose presetOf(char shape) {
  const speechmap::VisemeTable& table = speechmap::defaultVisemeTable();
  auto p = table.preset(table.rhubarb.at(std::string(1, shape)));
  return face::Pose(p.begin(), p.end());
}

TEST(MouthShapes, VisemePresetsOfEachRhubarbShapeComeBackAsThatShape) {
  for (char shape : std::string("ABCDEFX")) EXPECT_EQ(shapeOf(presetOf(shape)), shape) << shape;
}

TEST(MouthShapes, GAndHNeedTheVisemeHint) {
  for (char shape : {'G', 'H'}) {
    char measured = shapeOf(presetOf(shape));
    EXPECT_NE(std::string("ABCDEF").find(measured), std::string::npos) << shape << " measured as " << measured;
  }
  EXPECT_EQ(hintedShape("F"), 'G');  // ARPAbet f
  EXPECT_EQ(hintedShape("v"), 'G');
  EXPECT_EQ(hintedShape("fv"), 'G');  // the class itself
  EXPECT_EQ(hintedShape("L"), 'H');
  EXPECT_EQ(hintedShape("rhubarb:H"), 'H');
  EXPECT_EQ(hintedShape("AA"), 0);
  EXPECT_EQ(hintedShape(""), 0);
  EXPECT_THROW(hintedShape("qq"), std::runtime_error);
}

TEST(MouthShapes, OpeningTheJawOpensTheShape) {
  // Closed lips (a little squeeze, so not at rest) opened by the jaw: A -> B -> C -> D.
  const std::string order = "ABCD";
  size_t last = 0;
  for (int k = 0; k <= 50; ++k) {
    const double jaw = k / 50.0;
    char s = shapeOf({{"jaw", jaw}, {"orbicularis_oris", 0.1}});
    size_t rank = order.find(s);
    ASSERT_NE(rank, std::string::npos) << "jaw " << jaw << " gave " << s;
    EXPECT_GE(rank, last) << "jaw " << jaw;
    last = rank;
  }
  EXPECT_EQ(last, 3u);
  EXPECT_EQ(shapeOf({{"jaw", 0.0}}), 'X');
}

TEST(MouthShapes, HintedFramesUseGAndHButRestStaysX) {
  speechmap::FrameTracks in;
  in.fps = 25;
  in.frame_count = 3;
  in.tracks["jaw"] = {0.0, 0.1, 0.2};
  in.visemes = {"F", "F", "L"};
  const ExportOptions options;
  EXPECT_EQ(frameShapes(in, options), (std::vector<char>{'X', 'G', 'H'}));
  in.visemes.clear();
  std::vector<char> unhinted = frameShapes(in, options);
  EXPECT_EQ(unhinted[0], 'X');
  EXPECT_EQ(unhinted[1], 'B');
  in.tracks["nose_wiggle"] = {0, 0, 0};
  EXPECT_THROW(frameShapes(in, options), std::runtime_error);
}

TEST(MouthShapes, CuesTileTheFramesHoldShortOnesAndNeverInventAShape) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<char> frames;
    int n = 1 + int(rng() % 60);
    while (int(frames.size()) < n) {  // runs of 1..5 frames
      char s = "ABCDEFGHX"[rng() % 9];
      for (int k = 1 + int(rng() % 5); k > 0 && int(frames.size()) < n; --k) frames.push_back(s);
    }
    std::vector<MouthCue> cues = mouthCues(frames, 2);
    ASSERT_FALSE(cues.empty());
    EXPECT_EQ(cues.front().start, 0);
    EXPECT_EQ(cues.back().end, n);
    for (size_t c = 0; c < cues.size(); ++c) {
      if (c) {
        EXPECT_EQ(cues[c].start, cues[c - 1].end);
        EXPECT_NE(cues[c].shape, cues[c - 1].shape);
      }
      if (n >= 2) {
        EXPECT_GE(cues[c].end - cues[c].start, 2) << "trial " << trial;
      }
      bool seen = false;  // the cue's shape sounds somewhere in its own frames
      for (int f = cues[c].start; f < cues[c].end; ++f) seen |= frames[f] == cues[c].shape;
      EXPECT_TRUE(seen) << "trial " << trial;
    }
    // Runs already long enough are kept as they are.
    std::vector<MouthCue> kept = mouthCues(frames, 1);
    for (const MouthCue& cue : kept)
      for (int f = cue.start; f < cue.end; ++f) EXPECT_EQ(frames[f], cue.shape);
  }
}

std::string cueString(const std::vector<MouthCue>& cues) {
  std::string s;
  for (const MouthCue& c : cues) s += std::string(c.end - c.start, c.shape);
  return s;
}

TEST(MouthShapes, AOneFramePeakOrClosureIsKeptNotFlickered) {
  auto cues = [](const std::string& frames) {
    return cueString(mouthCues(std::vector<char>(frames.begin(), frames.end()), 2));
  };
  EXPECT_EQ(cues("BBBDBBB"), "BBBDDBB");   // the peak takes a frame from a neighbour
  EXPECT_EQ(cues("BBCDCBBB"), "BBDDDBBB"); // in-between frames join the peak
  EXPECT_EQ(cues("CCCACCC"), "CCCAACC");   // a one-frame closure stays closed
  EXPECT_EQ(cues("XXXBXXX"), "XXXBBXX");
  EXPECT_EQ(cues("DDDCBBB"), "DDDDBBB");   // a passing shape joins the more salient side
  EXPECT_EQ(cues("ABAB"), "AAAA");         // no neighbour can spare a frame
}

}  // namespace
}  // namespace phonoscope::exporters
