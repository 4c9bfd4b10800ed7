// Variations from seeds (render/variation.h) and the looks they and identities give the
// renderer: seed 0 changes nothing, draws stay in their documented ranges, the head motion
// is rigid, small and smooth, blinks come at a natural rate with the lids shut at their
// peaks, and the varied camera, light and palette change the picture while the face stays
// in frame (tests/pipeline/varied_render_test.cpp: the blinks in rendered clips).
#include "face/face_model.h"
#include "face/identity.h"
#include "render/render.h"
#include "render/variation.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

using namespace phonoscope;
using namespace phonoscope::render;

namespace {

RenderOptions small() {
  RenderOptions o;
  o.width = 320, o.height = 240;
  return o;
}

// The bounds of the pixels that are not the background: x0, y0, x1, y1.
glm::ivec4 subjectBox(const Image& im, const RenderOptions& options) {
  glm::ivec4 box(im.width, im.height, -1, -1);
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      if (!test::isBackground(im, x, y, options))
        box = {std::min(box.x, x), std::min(box.y, y), std::max(box.z, x), std::max(box.w, y)};
  return box;
}

}  // namespace

TEST(Variation, SeedZeroIsNone) {
  const Variation v = variationFromSeed(0);
  RenderOptions o;
  applyVariation(v, o);
  EXPECT_EQ(o.camera.azimuth_deg, 0.f);
  EXPECT_EQ(o.camera.distance_scale, 1.f);
  EXPECT_EQ(o.light.tint, glm::vec3(1.f));
  EXPECT_EQ(headMotionAt(v, 1.3), glm::mat4(1.f));
  EXPECT_TRUE(blinkStarts(v, 600).empty());
}

TEST(Variation, DrawsStayInTheirRangesAndSpread) {
  float azimuthLow = 1e9, azimuthHigh = -1e9;
  for (std::uint64_t seed = 1; seed <= 1000; ++seed) {
    const Variation v = variationFromSeed(seed);
    ASSERT_NO_THROW(validate(v.camera));
    ASSERT_NO_THROW(validate(v.light));
    EXPECT_LE(std::abs(v.light.azimuth_deg), 25.f);
    EXPECT_LE(std::abs(v.light.elevation_deg), 15.f);
    EXPECT_LE(std::abs(v.camera.azimuth_deg), 6.f);
    EXPECT_LE(std::abs(v.camera.elevation_deg), 4.f);
    EXPECT_GE(v.camera.distance_scale, 0.94f);
    EXPECT_LE(v.camera.distance_scale, 1.08f);
    EXPECT_GE(v.blinks_per_minute, 14);
    EXPECT_LE(v.blinks_per_minute, 20);
    EXPECT_GE(v.blink_s, 0.10);
    EXPECT_LE(v.blink_s, 0.15);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(v.light.tint[k], 1.f, 0.22f);
    azimuthLow = std::min(azimuthLow, v.camera.azimuth_deg), azimuthHigh = std::max(azimuthHigh, v.camera.azimuth_deg);
  }
  EXPECT_LT(azimuthLow, -5.5f);
  EXPECT_GT(azimuthHigh, 5.5f);
  EXPECT_EQ(variationJson(variationFromSeed(7)), variationJson(variationFromSeed(7)));
  EXPECT_NE(variationJson(variationFromSeed(7)), variationJson(variationFromSeed(8)));
  EXPECT_THROW(variationFromSeed(face::kMaxSeed + 1), std::runtime_error);
}

TEST(Variation, TheHeadMovesRigidlyALittleAndSmoothly) {
  const glm::vec3 mouth(0, 0, 10), eye(31.5f, 66, -12), chin(0, -45, -12);
  for (std::uint64_t seed : {1u, 2u, 3u, 1000u}) {
    const Variation v = variationFromSeed(seed);
    double largest = 0;
    for (double t = 0; t < 20; t += 0.04) {
      const glm::mat4 m = headMotionAt(v, t), next = headMotionAt(v, t + 0.04);
      const auto at = [](const glm::mat4& x, const glm::vec3& p) { return glm::vec3(x * glm::vec4(p, 1.f)); };
      // Rigid: distances between points kept.
      EXPECT_NEAR(glm::distance(at(m, mouth), at(m, eye)), glm::distance(mouth, eye), 1e-3);
      EXPECT_NEAR(glm::distance(at(m, chin), at(m, eye)), glm::distance(chin, eye), 1e-3);
      largest = std::max(largest, double(glm::distance(at(m, mouth), mouth)));
      // Smooth: under 1 mm from one 25 fps frame to the next.
      EXPECT_LT(glm::distance(at(m, mouth), at(next, mouth)), 1.0) << seed << " t " << t;
    }
    EXPECT_GT(largest, 1.0) << seed;  // it does move
    EXPECT_LT(largest, 12.0) << seed;  // a few mm and degrees
  }
}

// moveHead: the face moves by the whole motion, the clothed shoulders not at all, the neck
// by a share of it that grows toward the jaw.
TEST(Variation, TheShouldersStayStillAsTheHeadMovesAndTheNeckBends) {
  const face::PosedFace posed = face::poseFace(test::defaultModel(), {});
  face::TriangleMesh moved = posed.mesh;
  ASSERT_EQ(moved.normals.size(), moved.positions.size());
  const glm::vec3 pivot(0, -70, -80);
  const glm::mat4 m = glm::translate(glm::rotate(glm::translate(glm::mat4(1.f), pivot + glm::vec3(1.5f, 0, 1)),
                                                 glm::radians(3.f), glm::normalize(glm::vec3(0.3f, 1, 0.2f))),
                                     -pivot);
  moveHead(moved, m);
  const auto full = [&](const glm::vec3& p) { return glm::vec3(m * glm::vec4(p, 1.f)); };
  std::size_t neck = 0;
  for (std::size_t i = 0; i < moved.positions.size(); ++i) {
    const glm::vec3 &before = posed.mesh.positions[i], &after = moved.positions[i];
    const float share = glm::distance(after, before) / std::max(glm::distance(full(before), before), 1e-6f);
    if (i >= posed.shoulders.first_vertex && i < posed.shoulders.end_vertex) {
      EXPECT_LT(glm::distance(after, before), 1e-3f) << "shoulder vertex " << i;
    } else if (before.y >= -60) {
      EXPECT_LT(glm::distance(after, full(before)), 1e-3f) << "vertex " << i << " at y " << before.y;
    } else if (before.y > -95) {
      ++neck;
      EXPECT_TRUE(share > 0 && share < 1.001f) << "neck vertex " << i << " at y " << before.y;
    }
    EXPECT_NEAR(glm::length(moved.normals[i]), 1, 1e-4);
  }
  EXPECT_GT(neck, 50u);  // the neck is there, and bends
}

TEST(Variation, BlinksComeAtANaturalRateAndShutTheLidsAtTheirTimes) {
  for (std::uint64_t seed : {1u, 5u, 77u}) {
    const Variation v = variationFromSeed(seed);
    const std::vector<double> starts = blinkStarts(v, 600);
    EXPECT_NEAR(starts.size() / 10.0, v.blinks_per_minute, 2.0) << seed;
    for (std::size_t k = 1; k < starts.size(); ++k) EXPECT_GT(starts[k] - starts[k - 1], v.blink_s);
    const double t0 = starts[3];
    EXPECT_EQ(blinkAt(v, starts, t0 - 0.01), 0);
    EXPECT_NEAR(blinkAt(v, starts, t0 + v.blink_s / 3), 1.0, 1e-9);
    EXPECT_GT(blinkAt(v, starts, t0 + v.blink_s / 2), 0.5);
    EXPECT_EQ(blinkAt(v, starts, t0 + v.blink_s + 0.001), 0);
  }
}

TEST(Variation, CameraLightAndPaletteChangeThePictureWithTheFaceInFrame) {
  const face::TriangleMesh mesh = face::poseMesh(test::defaultModel(), {{"jaw", 0.3}});
  const RenderOptions plain = small();
  Renderer base(plain);
  const Image reference = base.render(mesh);
  EXPECT_EQ(reference.rgb, base.render(mesh).rgb);  // the same options, the same pixels
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    RenderOptions o = plain;
    applyVariation(variationFromSeed(seed), o);
    o.palette = face::identityPalette(face::identityFromSeed(seed));
    Renderer varied(o);
    const Image image = varied.render(mesh);
    EXPECT_GT(test::meanDifference(image, reference), 2.0) << seed;
    const glm::ivec4 box = subjectBox(image, o);
    // The face is whole in the frame: background on both sides and above the crown.
    EXPECT_GT(box.x, 10) << seed;
    EXPECT_LT(box.z, o.width - 10) << seed;
    EXPECT_GT(box.y, 0) << seed;
    Renderer again(o);
    EXPECT_EQ(again.render(mesh).rgb, image.rgb) << seed;
  }
}

TEST(Variation, TheLightsTurnWithTheirAzimuth) {
  const face::TriangleMesh mesh = face::poseMesh(test::defaultModel(), {});
  const auto sideBrightness = [&](float azimuth) {
    RenderOptions o = small();
    o.light.azimuth_deg = azimuth;
    const Image im = Renderer(o).render(mesh);
    const ViewCamera camera = viewCameras(o).front();
    // Cheeks: the face's right (image left) against its left (image right).
    const glm::vec2 right = projectToImage(camera, {-45.f, 20.f, -10.f}), left = projectToImage(camera, {45.f, 20.f, -10.f});
    const auto grey = [&](const glm::vec2& p) {
      const std::uint8_t* q = im.pixel(int(p.x), int(p.y));
      return q[0] + q[1] + q[2];
    };
    return grey(right) - grey(left);
  };
  // The key light is high on the image's left; turned toward the image's right, the
  // image-left cheek loses light against the image-right one.
  EXPECT_GT(sideBrightness(-40), sideBrightness(40) + 20);
}
