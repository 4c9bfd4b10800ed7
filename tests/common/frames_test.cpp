// The one frame rule: frame n spans [n / fps, (n + 1) / fps).
#include "common/frames.h"

#include <gtest/gtest.h>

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

TEST(Frames, FrameAtIsTheFrameHoldingTheTime) {
  EXPECT_EQ(frameAt(0.0, 25), 0);
  EXPECT_EQ(frameAt(0.039, 25), 0);
  EXPECT_EQ(frameAt(0.04, 25), 1);         // frame / fps is that frame's start
  EXPECT_EQ(frameAt(7 / 30.0, 30), 7);
  EXPECT_EQ(frameAt(2.999, 1), 2);
}
