// The one frame rule: frame n spans [n / fps, (n + 1) / fps).
#include "common/frames.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace phonoscope::common;

TEST(Frames, CountCoversTheDuration) {
  EXPECT_EQ(frameCount(3.0, 25.0), 75);
  EXPECT_EQ(frameCount(3.01, 25.0), 76);
  EXPECT_EQ(frameCount(1.0, 24.0), 24);
  EXPECT_EQ(frameCount(2.95, 25.0), 74);   // 73.75 frames: the 74th starts before the end
  EXPECT_EQ(frameCount(0.2, 50.0), 10);    // 0.2 * 50 is 10.000000000000002 in binary
  EXPECT_EQ(frameCount(0.0, 24.0), 0);
  EXPECT_EQ(frameCount(-1.0, 24.0), 0);
  EXPECT_EQ(frameCount(1.0, 0.0), 0);
}

TEST(Frames, CountsPastTheLimitAreRefusedSayingSo) {
  EXPECT_EQ(frameCount(40000.0, 25.0), kMaxFrames);
  try {
    frameCount(3600.0 * 12, 1000.0);
    FAIL() << "12 hours at 1000 fps counted";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "43200.00 s at 1000 fps: 43200000 frames, more than 1000000, the limit of a clip or track");
  }
  EXPECT_THROW(frameCount(1e300, 25.0), std::runtime_error);
  EXPECT_NO_THROW(requireFrameLimit(kMaxFrames, "x"));
  EXPECT_THROW(requireFrameLimit(kMaxFrames + 1, "x"), std::runtime_error);
}

TEST(Frames, FrameAtIsTheFrameHoldingTheTime) {
  EXPECT_EQ(frameAt(0.0, 25), 0);
  EXPECT_EQ(frameAt(0.039, 25), 0);
  EXPECT_EQ(frameAt(0.04, 25), 1);         // frame / fps is that frame's start
  EXPECT_EQ(frameAt(7 / 30.0, 30), 7);
  EXPECT_EQ(frameAt(2.999, 1), 2);
  EXPECT_EQ(frameAt(1e300, 25), 1 << 30);  // far past every limit, still an int
  EXPECT_EQ(frameAt(-1e300, 25), -(1 << 30));
  EXPECT_EQ(frameAt(std::nan(""), 25), -(1 << 30));
}
