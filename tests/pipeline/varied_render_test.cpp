// Clips rendered with a variation (pipeline::renderTracks): the lids shut at the blinks the
// variation drew and are open between them, the head moves from frame to frame, and the
// same request draws the same frames.
#include "image/image.h"
#include "pipeline/pipeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace phonoscope;

namespace {

constexpr double kFps = 50;  // 20 ms frames: a blink of 100-150 ms spans 5 to 7 of them

// 6 s of the face at rest.
speechmap::FrameTracks restTracks() {
  speechmap::FrameTracks t;
  t.fps = kFps, t.frame_count = int(6 * kFps), t.method = "test";
  t.tracks["jaw"] = std::vector<double>(t.frame_count, 0.0);
  return t;
}

// Pixels of the eyes (sclera, iris, pupil: no more red than blue, within 25 levels, where
// the skin and the brows are far redder) in the eyes' box, widened for the head's motion.
int eyePixels(const image::Image& im, const render::ViewCamera& camera) {
  const glm::vec2 a = render::projectToImage(camera, {-55.f, 82.f, 0.f});
  const glm::vec2 b = render::projectToImage(camera, {55.f, 50.f, 0.f});
  int n = 0;
  for (int y = std::max(0, int(a.y)); y <= std::min(im.height - 1, int(b.y)); ++y)
    for (int x = std::max(0, int(a.x)); x <= std::min(im.width - 1, int(b.x)); ++x) {
      const std::uint8_t* p = im.pixel(x, y);
      n += int(p[0]) - int(p[2]) < 25;
    }
  return n;
}

image::Image frame(const fs::path& folder, int index) {
  char name[32];
  std::snprintf(name, sizeof name, "%06d.png", index);
  return image::readPng((folder / name).string());
}

}  // namespace

TEST(VariedRender, TheLidsShutAtTheDrawnBlinksAndTheHeadMoves) {
  const fs::path folder = fs::temp_directory_path() / ("phonoscope_varied_" + std::to_string(::getpid()));
  for (std::uint64_t seed : {4u, 21u}) {
    fs::remove_all(folder);
    fs::create_directories(folder);
    pipeline::RenderRequest r;
    r.clip.render.width = 320, r.clip.render.height = 240;
    r.clip.format = render::ClipFormat::PngFrames;
    r.clip.fps = kFps;
    r.variation = render::variationFromSeed(seed);
    pipeline::renderTracks(restTracks(), r, folder.string() + "/");
    render::RenderOptions seen = r.clip.render;
    render::applyVariation(r.variation, seen);
    const render::ViewCamera camera = render::viewCameras(seen).front();

    const std::vector<double> blinks = render::blinkStarts(r.variation, 6.0);
    ASSERT_GE(blinks.size(), 1u) << seed;
    const double peak = blinks[0] + r.variation.blink_s / 3;
    const int shut = eyePixels(frame(folder, int(std::lround(peak * kFps))), camera);
    // Open: half way to the first blink (the first gap is at least 1.5 s).
    const int before = int(std::lround(blinks[0] / 2 * kFps));
    const int open = eyePixels(frame(folder, before), camera);
    EXPECT_GT(open, 40) << seed;
    EXPECT_LT(shut, open / 4) << seed << ": blink at " << blinks[0] << " s";
    // The head moves: frames half a second apart (both before the blink) differ though the
    // face holds its pose.
    EXPECT_NE(frame(folder, before).rgb, frame(folder, before + 25).rgb) << seed;
  }
  fs::remove_all(folder);
}
