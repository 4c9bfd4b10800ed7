// The batch's per-frame mouth labels against the frames the renderer drew: with an identity
// and a variation (camera, light, head motion) the projected mouth box still holds the dark
// opening of an open mouth, frame by frame, and the opening is where the head motion took
// the labels, not where the head would be without it; the mouth clip's window follows the
// head, so the opening stays put in it.
#include "batch/detail/labels.h"
#include "image/image.h"
#include "image/video.h"
#include "pipeline/pipeline.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cstdio>
#include <filesystem>
#include <tuple>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace phonoscope;

namespace {

// 2 s at 25 fps: the jaw opens wide from frame 10 to frame 40, shut otherwise.
speechmap::FrameTracks openingTracks() {
  speechmap::FrameTracks t;
  t.fps = 25, t.frame_count = 50, t.method = "test";
  std::vector<double> jaw(50, 0.0);
  for (int f = 10; f <= 40; ++f) jaw[f] = 0.7;
  t.tracks["jaw"] = jaw;
  return t;
}

pipeline::RenderRequest request(std::uint64_t identity, std::uint64_t variation,
                                render::View view = render::View::Front) {
  pipeline::RenderRequest r;
  r.clip.render.width = 320, r.clip.render.height = 240;
  r.clip.render.view = view;
  r.clip.format = render::ClipFormat::PngFrames;
  r.clip.fps = 25;
  r.identity = face::identityFromSeed(identity);
  r.variation = render::variationFromSeed(variation);
  return r;
}

struct Dark {
  int inside = 0, outside = 0;
};

// The mouth cavity's dark pixels (every channel below 45) near the box `b` (x0, y0, x1, y1):
// inside it (give or take a pixel), and in a band 25 pixels around it outside.
Dark darkPixels(const image::Image& im, const nlohmann::json& b) {
  const double x0 = b[0], y0 = b[1], x1 = b[2], y1 = b[3];
  Dark d;
  for (int y = std::max(0, int(y0) - 25); y < std::min(im.height, int(y1) + 25); ++y)
    for (int x = std::max(0, int(x0) - 25); x < std::min(im.width, int(x1) + 25); ++x) {
      const std::uint8_t* p = im.pixel(x, y);
      if (!(p[0] < 45 && p[1] < 45 && p[2] < 45)) continue;
      const bool in = x >= x0 - 1 && x <= x1 + 1 && y >= y0 - 1 && y <= y1 + 1;
      (in ? d.inside : d.outside)++;
    }
  return d;
}

}  // namespace

TEST(MouthLabels, WithIdentityAndVariationTheBoxHoldsTheRenderedOpening) {
  const fs::path folder = fs::temp_directory_path() / ("phonoscope_labels_" + std::to_string(::getpid()) + "/");
  // The mouth view sees the head's motion at about 4 pixels a millimetre.
  const std::tuple<std::uint64_t, std::uint64_t, render::View> cases[] = {
      {0, 0, render::View::Front}, {5, 9, render::View::Front}, {12, 31, render::View::Front},
      {12, 31, render::View::Mouth}};
  for (auto [identity, variation, view] : cases) {
    fs::remove_all(folder);
    fs::create_directories(folder);
    const speechmap::FrameTracks tracks = openingTracks();
    pipeline::RenderRequest r = request(identity, variation, view);
    pipeline::renderTracks(tracks, r, folder.string());
    r.clip.frame_count = tracks.frame_count;
    const nlohmann::json labels = batch::detail::mouthLabels(tracks, r);
    ASSERT_EQ(labels.size(), 50u);
    for (int frame : {15, 25, 35}) {
      char name[32];
      std::snprintf(name, sizeof name, "%06d.png", frame);
      const image::Image im = image::readPng((folder / name).string());
      const Dark d = darkPixels(im, labels[frame]["box"]);
      const std::string what = "identity " + std::to_string(identity) + " variation " + std::to_string(variation) +
                               " view " + render::viewName(view) + " frame " + std::to_string(frame);
      EXPECT_GT(d.inside, 60) << what;
      EXPECT_LT(d.outside, d.inside / 10) << what;
    }
  }
  fs::remove_all(folder);
}

// The centroid of the dark opening near the box `b`: the mouth's inside and the lip line
// around it (luminance below 45: the lip line is a dark red, which a test of each channel
// would leave out, and without it the deepest, darkest inside would stand for the opening,
// which moves less than the lips when the head turns).
glm::dvec2 openingCentre(const image::Image& im, const nlohmann::json& b) {
  glm::dvec2 sum(0);
  int n = 0;
  for (int y = std::max(0, int(b[1]) - 25); y < std::min(im.height, int(b[3]) + 25); ++y)
    for (int x = std::max(0, int(b[0]) - 25); x < std::min(im.width, int(b[2]) + 25); ++x) {
      const std::uint8_t* p = im.pixel(x, y);
      if (0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2] < 45) sum += glm::dvec2(x + 0.5, y + 0.5), ++n;
    }
  return sum / double(std::max(n, 1));
}

glm::dvec2 boxCentre(const nlohmann::json& b) {
  return {0.5 * (b[0].get<double>() + b[2].get<double>()), 0.5 * (b[1].get<double>() + b[3].get<double>())};
}

// The mouth held open (frames 10-40 hold one pose) while the head moves: from frame to
// frame the rendered opening moves as its labelled box does, within 2 px of the 7-8 px the
// head moves it (labels left without the motion miss by that much; the shaded inside of
// the mouth and the tongue lie behind the lips and turn with the head a little apart).
TEST(MouthLabels, TheLabelsFollowTheRenderedHeadMotion) {
  const fs::path folder = fs::temp_directory_path() / ("phonoscope_motion_" + std::to_string(::getpid()) + "/");
  fs::remove_all(folder);
  fs::create_directories(folder);
  const speechmap::FrameTracks tracks = openingTracks();
  pipeline::RenderRequest r = request(12, 31, render::View::Mouth);
  pipeline::renderTracks(tracks, r, folder.string());
  r.clip.frame_count = tracks.frame_count;
  const nlohmann::json labels = batch::detail::mouthLabels(tracks, r);
  const auto seen = [&](int frame) {
    char name[32];
    std::snprintf(name, sizeof name, "%06d.png", frame);
    return openingCentre(image::readPng((folder / name).string()), labels[frame]["box"]);
  };
  const int first = 14;
  const glm::dvec2 seenFirst = seen(first), labelFirst = boxCentre(labels[first]["box"]);
  double largest = 0;
  for (int frame = first + 2; frame <= 38; frame += 2) {
    const glm::dvec2 moved = seen(frame) - seenFirst, labelled = boxCentre(labels[frame]["box"]) - labelFirst;
    EXPECT_LT(glm::distance(moved, labelled), 2.0) << "frame " << frame << ": the opening moved " << moved.x << ", "
                                                   << moved.y << " px, its label " << labelled.x << ", " << labelled.y;
    largest = std::max(largest, glm::length(moved));
  }
  EXPECT_GT(largest, 4.0);  // the head did move the mouth
  fs::remove_all(folder);
}

TEST(MouthLabels, TheHeadMotionMovesTheLabels) {
  const speechmap::FrameTracks tracks = openingTracks();
  pipeline::RenderRequest still = request(0, 0), moving = request(0, 9);
  still.clip.frame_count = moving.clip.frame_count = tracks.frame_count;
  const nlohmann::json a = batch::detail::mouthLabels(tracks, still), b = batch::detail::mouthLabels(tracks, moving);
  // Still: the closed frames' boxes are all one; moving, they differ from frame to frame.
  EXPECT_EQ(a[0]["box"], a[5]["box"]);
  EXPECT_NE(b[0]["box"], b[5]["box"]);
}

// The mouth clip follows the head: with the mouth held open (frames 10-40) while the head
// moves it across the clip, the rendered opening stays put in the mouth clip (seen in its
// decoded frames, front view at 640x480), where one window for the whole clip would let it
// drift as far as the head takes it.
TEST(MouthLabels, TheMouthClipHoldsTheMouthStillAsTheHeadMoves) {
  const fs::path folder = fs::temp_directory_path() / ("phonoscope_crop_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  const speechmap::FrameTracks tracks = openingTracks();
  pipeline::RenderRequest r = request(12, 31);
  r.clip.render.width = 640, r.clip.render.height = 480;
  r.clip.format = render::ClipFormat::Video;
  const std::string clip = (folder / "clip.mp4").string(), mouth = (folder / "mouth.mp4").string();
  pipeline::renderTracks(tracks, r, clip);
  r.clip.frame_count = tracks.frame_count;
  const nlohmann::json labels = batch::detail::mouthLabels(tracks, r);
  const glm::ivec2 crop(96, 96);
  const std::vector<batch::detail::MouthWindow> windows = batch::detail::mouthWindows(labels, r, crop);
  ASSERT_EQ(windows.size(), 50u);
  batch::detail::writeMouthClip(clip, r.clip, windows, crop, mouth);
  image::VideoReader clipFrames(clip), mouthFrames(mouth);
  ASSERT_EQ(mouthFrames.width(), 96);
  ASSERT_EQ(mouthFrames.height(), 96);
  const nlohmann::json whole = {0, 0, 96, 96};
  image::Image big, small;
  glm::dvec2 firstInClip(0), firstInCrop(0);
  double driftInClip = 0, driftInCrop = 0;
  for (int frame = 0; frame < 50; ++frame) {
    ASSERT_TRUE(clipFrames.next(big) && mouthFrames.next(small)) << "frame " << frame;
    if (frame < 12 || frame > 38) continue;
    const batch::detail::MouthWindow& w = windows[std::size_t(frame)];
    EXPECT_DOUBLE_EQ(w.width, windows[0].width);
    // The opening where the clip shows it, and where the mouth clip does (in the clip's
    // pixels: its place in the window).
    const glm::dvec2 inClip = openingCentre(big, labels[frame]["box"]);
    const glm::dvec2 inCrop = openingCentre(small, whole) * (w.width / crop.x);
    if (frame == 12) firstInClip = inClip, firstInCrop = inCrop;
    driftInClip = std::max(driftInClip, glm::distance(inClip, firstInClip));
    driftInCrop = std::max(driftInCrop, glm::distance(inCrop, firstInCrop));
  }
  std::printf("the held-open mouth moves %.2f px in the clip, %.2f px in the mouth clip (clip pixels)\n", driftInClip,
              driftInCrop);
  EXPECT_GT(driftInClip, 3.0);  // the head did move the mouth
  // What is left (1.3 px of 4.6 here) is the opening's own look changing as the head
  // pitches: the inside of the mouth seen from another angle, not the lips moving.
  EXPECT_LT(driftInCrop, driftInClip / 3);
  fs::remove_all(folder);
}
