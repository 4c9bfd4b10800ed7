// Tracing real speech video: the GRID clips (Cooke et al. 2006; 360x288, 25 fps).
// The closed and open frames below were annotated by eye from the video frames, with
// the sound's pauses and voiced stretches for the timing of the words.
#include "grid.h"

#include <algorithm>
#include <cmath>

namespace fit = phonoscope::fitting;

namespace {

const char* kClips[] = {"bbaf2n", "lbax4n", "pwij3p", "sbwe5n", "swiz3n"};

struct Annotation {
  const char* clip;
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
double relativeOpening(const fit::Trace& trace, int frame) {
  fit::KeySet keys = fit::keysFromTrace(trace, {frame});
  return *fit::innerOpening(keys.keys.at(0)) / *fit::mouthWidth(keys.keys.at(0));
}

}  // namespace

TEST(GridTrace, AFaceOnEveryFrame) {
  SKIP_WITHOUT_GRID();
  for (const char* name : kClips) {
    const fit::Trace& trace = grid::trace(name);
    EXPECT_EQ(trace.frames.size(), 75u) << name;
    EXPECT_EQ(trace.image_width, 360);
    EXPECT_EQ(trace.image_height, 288);
    EXPECT_DOUBLE_EQ(trace.fps, 25);
    EXPECT_TRUE(fit::framesWithoutFace(trace).empty()) << name << ": " << fit::frameRanges(fit::framesWithoutFace(trace));
  }
}

TEST(GridTrace, InnerLipsMeetOnClosedFramesAndPartOnOpenVowels) {
  SKIP_WITHOUT_GRID();
  // Near zero: dlib's inner contour of pressed lips stays a pixel or two apart (about
  // 3 % of the mouth width); open vowels here are 15-30 %.
  for (const Annotation& a : kClosed)
    for (int f : a.frames)
      EXPECT_LT(std::abs(relativeOpening(grid::trace(a.clip), f)), 0.09) << a.clip << " " << a.what << " frame " << f;
  for (const Annotation& a : kOpen)
    for (int f : a.frames)
      EXPECT_GT(relativeOpening(grid::trace(a.clip), f), 0.15) << a.clip << " " << a.what << " frame " << f;
}

TEST(GridTrace, StillMouthJitterIsWellUnderAPixel) {
  SKIP_WITHOUT_GRID();
  // The final silence: RMS frame-to-frame movement of the lip points.
  for (const char* name : kClips) {
    const fit::Trace& trace = grid::trace(name);
    double sum = 0;
    int n = 0;
    for (int t = 67; t < 74; ++t)
      for (int i = 48; i < 68; ++i, ++n) sum += (trace.frames[t + 1].points[i] - trace.frames[t].points[i]).squaredNorm();
    EXPECT_LT(std::sqrt(sum / n), 0.5) << name;
  }
}

TEST(GridTrace, KeysAtAccentsComeEveryThreeToEightFrames) {
  SKIP_WITHOUT_GRID();
  for (const char* name : kClips) {
    const fit::Trace& trace = grid::trace(name);
    std::vector<int> accents = fit::videoAccentFrames(grid::clip(name), trace.fps);
    EXPECT_GE(accents.size(), 3u) << name;
    std::vector<int> keys = fit::keysAtAccents(accents, fit::innerOpenings(trace));
    double spacing = double(trace.frames.size()) / keys.size();
    EXPECT_GE(spacing, 3.0) << name;
    EXPECT_LE(spacing, 8.0) << name;
    for (int a : accents)  // each accent has a key within two frames
      EXPECT_TRUE(std::any_of(keys.begin(), keys.end(), [&](int k) { return std::abs(k - a) <= 2; }))
          << name << " accent " << a;
  }
}

TEST(GridTrace, SameVideoSamePoints) {
  SKIP_WITHOUT_GRID();
  fit::Trace again = fit::traceVideo(grid::clip("sbwe5n"), grid::model());
  const fit::Trace& first = grid::trace("sbwe5n");
  ASSERT_EQ(again.frames.size(), first.frames.size());
  for (size_t t = 0; t < again.frames.size(); ++t)
    for (int i = 0; i < 68; ++i) ASSERT_EQ(again.frames[t].points[i], first.frames[t].points[i]) << t << " " << i;
}
