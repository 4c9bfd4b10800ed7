// Images: PNG round trips and refusals, text set where asked, lines and dots covering what
// their geometry covers, bilinear resampling, and video frames as ffmpeg decodes them.
#include "image/image.h"
#include "image/video.h"

#include "common/subprocess.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace phonoscope::image;
namespace fs = std::filesystem;

namespace {

fs::path temp(const std::string& name) { return fs::temp_directory_path() / ("phonoscope_image_" + name); }

int changed(const Image& a, const Image& b, int* lowest_row = nullptr) {
  int n = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      if (!std::equal(a.pixel(x, y), a.pixel(x, y) + 3, b.pixel(x, y))) {
        ++n;
        if (lowest_row) *lowest_row = std::min(*lowest_row, y);
      }
  return n;
}

}  // namespace

TEST(Png, RoundTripsExactly) {
  Image im(37, 21);
  for (std::size_t i = 0; i < im.rgb.size(); ++i) im.rgb[i] = std::uint8_t(i * 7919 % 251);
  writePng(im, temp("round.png"));
  const Image back = readPng(temp("round.png"));
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 21);
  EXPECT_EQ(back.rgb, im.rgb);
  fs::remove(temp("round.png"));
}

TEST(Png, BadFilesNameThePath) {
  std::ofstream(temp("bad.png")) << "not a picture";
  EXPECT_THROW(readPng(temp("bad.png")), std::runtime_error);
  EXPECT_THROW(readPng("/nonexistent-folder/x.png"), std::runtime_error);
  EXPECT_THROW(writePng(Image(4, 4), "/nonexistent-folder/x.png"), std::runtime_error);
  try {
    readPng(temp("bad.png"));
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), temp("bad.png").string() + ": not a PNG image");
  }
  fs::remove(temp("bad.png"));
  EXPECT_THROW(Image(kMaxSide + 1, 2), std::runtime_error);
}

TEST(Drawing, ALineCoversItsWidthAndNothingFarFromIt) {
  Image im(40, 20, {0, 0, 0});
  drawLine(im, 5, 10, 35, 10, {255, 255, 255}, 2);
  EXPECT_EQ(im.pixel(20, 9)[0], 255);   // rows 9 and 10 (centres 9.5, 10.5) lie within 1 px of y = 10
  EXPECT_EQ(im.pixel(20, 10)[0], 255);
  EXPECT_EQ(im.pixel(20, 12)[0], 0);
  EXPECT_EQ(im.pixel(2, 10)[0], 0);     // beyond the round cap
  drawDot(im, 10.5, 4.5, 2, {0, 255, 0});
  EXPECT_EQ(im.pixel(10, 4)[1], 255);
  EXPECT_EQ(im.pixel(15, 4)[1], 0);
}

TEST(Drawing, ResamplingInterpolatesBetweenPixelCentres) {
  Image two(2, 2);  // columns 0 and 200, two equal rows
  two.pixel(0, 0)[0] = two.pixel(0, 1)[0] = 0, two.pixel(1, 0)[0] = two.pixel(1, 1)[0] = 200;
  // Twice as large: output pixel x's centre lands at source x (x + 0.5) / 2 - 0.5.
  const Image big = resampled(two, 4, 4, 0, 0, 0.5, {0, 0, 0});
  EXPECT_EQ(big.pixel(1, 1)[0], 50);   // 0.25: a quarter of the way from column 0 to 1
  EXPECT_EQ(big.pixel(2, 2)[0], 150);  // 0.75
  EXPECT_EQ(big.pixel(0, 1)[0], 0);    // -0.25: between the background and column 0, both 0
  EXPECT_EQ(big.pixel(3, 1)[0], 150);  // 1.25: column 1 and the background beyond it
}

TEST(Text, ACaptionSitsCentredAtTheBottom) {
  Image plain(320, 240, {90, 110, 130}), captioned = plain;
  Caption("ma pa ba", 320, 240).draw(captioned);
  int top = 240;
  EXPECT_GT(changed(plain, captioned, &top), 200);
  EXPECT_GT(top, 240 * 4 / 5);  // only the bottom fifth changes
  Image other = plain;
  Caption("", 320, 240).draw(other);
  EXPECT_EQ(changed(plain, other), 0);
}

TEST(Text, LongerTextIsWiderAndBadTextIsRefused) {
  EXPECT_GT(TextLine("mmmm", 20).width(), TextLine("mm", 20).width());
  EXPECT_GT(TextLine("x", 40).height(), TextLine("x", 20).height());
  EXPECT_THROW(TextLine("bad \xFF text", 20), std::runtime_error);
  EXPECT_THROW(TextLine(std::string(kMaxTextCharacters + 1, 'a'), 12), std::runtime_error);
}

// The limit is in characters, not bytes, and named with the text it applies to.
TEST(Text, TextIsCheckedBeforeTheWorkNamingTheLimit) {
  std::string euros;
  for (std::size_t i = 0; i < kMaxTextCharacters; ++i) euros += "\xE2\x82\xAC";
  EXPECT_NO_THROW(requireTextLine(euros, "--caption"));
  try {
    requireTextLine(euros + "!", "--caption");
    FAIL() << "1001 characters taken";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "--caption: more than 1000 characters, the limit of a caption or label");
  }
  try {
    requireTextLine("a\xFF", "caption");
    FAIL() << "not UTF-8, taken";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "caption: not UTF-8 text");
  }
}

TEST(Video, FramesComeAsFfmpegDecodesThemCroppedAndScaled) {
  const fs::path clip = temp("pattern.mkv");
  // 10 frames of a test pattern at 25 fps, 64x48, lossless so the pixels are known.
  const auto made = phonoscope::common::runProgram({"ffmpeg", "-v", "error", "-y", "-f", "lavfi", "-i",
                                                    "testsrc=size=64x48:rate=25:duration=0.4", "-c:v", "ffv1",
                                                    "-pix_fmt", "rgb24", clip.string()});
  ASSERT_EQ(made.status, 0) << made.err;
  const VideoInfo info = probeVideo(clip.string());
  EXPECT_EQ(info.fps, 25);
  EXPECT_EQ(info.width, 64);
  EXPECT_EQ(info.height, 48);
  VideoReader all(clip.string());
  Image frame;
  int frames = 0;
  while (all.next(frame)) ++frames;
  EXPECT_EQ(frames, 10);
  VideoFormat half;
  half.crop = Crop{0, 0, 32, 48};
  half.width = 16, half.height = 24;
  VideoReader part(clip.string(), half);
  EXPECT_EQ(part.width(), 16);
  ASSERT_TRUE(part.next(frame));
  EXPECT_EQ(frame.height, 24);
  VideoFormat grey;
  grey.grey = true;
  std::vector<std::uint8_t> pixels;
  VideoReader g(clip.string(), grey);
  ASSERT_TRUE(g.next(pixels));
  EXPECT_EQ(pixels.size(), 64u * 48);
  fs::remove(clip);
  EXPECT_THROW(probeVideo(clip.string()), std::runtime_error);
}
