// Tracing real speech video: the GRID clips (Cooke et al. 2006; 360x288, 25 fps).
// The closed and open frames below were annotated by eye from the video frames, with
// the sound's pauses and voiced stretches for the timing of the words.
#include "grid.h"

#include <algorithm>
#include <cmath>

namespace keys = phonoscope::keys;
namespace trace = phonoscope::trace;

namespace {

const std::vector<const char*> kClips = {"bbaf2n", "lbax4n", "pwij3p", "sbwe5n", "swiz3n"};

struct Annotation {
  std::string clip;
  const char* what;
  std::vector<int> frames;
};

// Lips together: the final silence (frames 67-74 of every clip), the /b/ of "bin"
// (bbaf2n), the /p/ of "place" and of "please" (pwij3p).
const std::vector<Annotation> kClosed = {
    {"bbaf2n", "final silence", {67, 68, 69, 70, 71, 72, 73, 74}},
    {"lbax4n", "final silence", {67, 68, 69, 70, 71, 72, 73, 74}},
    {"pwij3p", "final silence", {67, 68, 69, 70, 71, 72, 73, 74}},
    {"sbwe5n", "final silence", {67, 68, 69, 70, 71, 72, 73, 74}},
    {"swiz3n", "final silence", {67, 68, 69, 70, 71, 72, 73, 74}},
    {"bbaf2n", "/b/ of bin", {10, 11, 12}},
    {"pwij3p", "/p/ of place", {10, 11, 12}},
    {"pwij3p", "/p/ of please", {42, 43, 44}},
};

// Open vowels, teeth showing: the /e/ of "f" and the /a/ of "now" (bbaf2n), the vowels
// of "place" and "please" (pwij3p).
const std::vector<Annotation> kOpen = {
    {"bbaf2n", "/e/ of f", {36, 37}},
    {"bbaf2n", "/a/ of now", {49, 50}},
    {"pwij3p", "vowel of place", {14, 15}},
    {"pwij3p", "vowel of please", {46, 47}},
};

// Inner-lip opening as a fraction of the mouth width, on one frame.
double relativeOpening(const trace::Trace& trace, int frame) {
  keys::KeySet keys = trace::keysFromTrace(trace, {frame});
  return *keys::innerOpening(keys.keys.at(0)) / *keys::mouthWidth(keys.keys.at(0));
}

}  // namespace

// One clip per test process (ctest runs each test on its own): traced once, then checked.
class GridClip : public ::testing::TestWithParam<const char*> {};

TEST_P(GridClip, FaceLipsJitterAndKeysAtAccents) {
  SKIP_WITHOUT_GRID();
  const std::string name = GetParam();
  const trace::Trace& trace = grid::trace(name);

  // A face on every frame.
  EXPECT_EQ(trace.frames.size(), 75u);
  EXPECT_EQ(trace.image_width, 360);
  EXPECT_EQ(trace.image_height, 288);
  EXPECT_DOUBLE_EQ(trace.fps, 25);
  EXPECT_TRUE(trace::framesWithoutFace(trace).empty()) << trace::frameRanges(trace::framesWithoutFace(trace));

  // Closed lips near zero: dlib's inner contour of pressed lips stays a pixel or two
  // apart (about 3 % of the mouth width); the open vowels here are 15-30 %.
  for (const Annotation& a : kClosed) {
    if (a.clip != name) continue;
    for (int f : a.frames) EXPECT_LT(std::abs(relativeOpening(trace, f)), 0.09) << a.what << ", frame " << f;
  }
  for (const Annotation& a : kOpen) {
    if (a.clip != name) continue;
    for (int f : a.frames) EXPECT_GT(relativeOpening(trace, f), 0.15) << a.what << ", frame " << f;
  }

  // A still mouth (the final silence): RMS frame-to-frame movement of the lip points.
  double sum = 0;
  int n = 0;
  for (int t = 67; t < 74; ++t)
    for (int i = 48; i < 68; ++i, ++n) sum += (trace.frames[t + 1].points[i] - trace.frames[t].points[i]).squaredNorm();
  EXPECT_LT(std::sqrt(sum / n), 0.5) << "pixels of jitter";

  // Keys at the sound track's accents: one every 3 to 8 frames, one near each accent.
  std::vector<int> accents = trace::videoAccentFrames(grid::clip(name));
  EXPECT_GE(accents.size(), 3u);
  std::vector<int> keys = trace::keysAtAccents(accents, trace::innerOpenings(trace));
  double spacing = double(trace.frames.size()) / keys.size();
  EXPECT_GE(spacing, 3.0);
  EXPECT_LE(spacing, 8.0);
  for (int a : accents)
    EXPECT_TRUE(std::any_of(keys.begin(), keys.end(), [&](int k) { return std::abs(k - a) <= 2; })) << "accent " << a;
}

INSTANTIATE_TEST_SUITE_P(Grid, GridClip, ::testing::ValuesIn(kClips));

TEST(GridTrace, SameVideoSamePoints) {
  SKIP_WITHOUT_GRID();
  trace::Trace again = trace::traceVideo(grid::clip("sbwe5n"), grid::model());
  const trace::Trace& first = grid::trace("sbwe5n");
  ASSERT_EQ(again.frames.size(), first.frames.size());
  for (size_t t = 0; t < again.frames.size(); ++t)
    for (int i = 0; i < 68; ++i) ASSERT_EQ(again.frames[t].points[i], first.frames[t].points[i]) << t << " " << i;
}
