// The skin's tint (face/skin_tint.h) against its formulas: each region's colour at its
// centre, nothing past its falloff or on the back of the head, the mottling's range, and
// regions that follow the landmarks.
#include "face/rig.h"
#include "face/skin_tint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace phonoscope::face;

namespace {

SkinTintOptions noMottle() {
  SkinTintOptions o;
  o.mottle = 0;
  return o;
}

const SkinRegion& region(const std::vector<SkinRegion>& regions, const std::string& name) {
  for (const SkinRegion& r : regions)
    if (name == r.name) return r;
  throw std::logic_error("no region " + name);
}

glm::vec3 tintAt(const glm::vec3& p, const SkinTintOptions& o, const std::map<std::string, Vec3>& landmarks = defaultRig().landmarks) {
  return skinTints({p}, landmarks, o).front();
}

void expectNear(const glm::vec3& a, const glm::dvec3& b) {
  EXPECT_NEAR(a.r, b.r, 1e-6);
  EXPECT_NEAR(a.g, b.g, 1e-6);
  EXPECT_NEAR(a.b, b.b, 1e-6);
}

}  // namespace

// The falloff: 1 at the centre, the truncated Gaussian at one sigma, 0 from three on.
TEST(SkinTint, RegionWeightIsATruncatedGaussian) {
  const SkinRegion r{"test", 10, 20, 4, 2, 0.1, {1, 1, 1}};
  const double floor = std::exp(-4.5);
  EXPECT_DOUBLE_EQ(regionWeight(r, 10, 20), 1.0);
  EXPECT_NEAR(regionWeight(r, 14, 20), (std::exp(-0.5) - floor) / (1 - floor), 1e-12);
  EXPECT_NEAR(regionWeight(r, 10, 18), (std::exp(-0.5) - floor) / (1 - floor), 1e-12);
  EXPECT_GT(regionWeight(r, 10 + 2.9 * 4, 20), 0.0);
  EXPECT_EQ(regionWeight(r, 10 + 3.01 * 4, 20), 0.0);
  EXPECT_EQ(regionWeight(r, 10, 20 - 3.01 * 2), 0.0);
}

// At the centre of a cheek, the bridge of the nose and the forehead nothing else reaches
// (the default face's regions lie over 3 sigma apart there): each is 1 + a d exactly.
// Under the lid the cheek's falloff reaches too: the product of the two factors.
TEST(SkinTint, EachRegionTintsItsCentreByItsOwnColour) {
  const SkinTintOptions o = noMottle();
  const auto regions = skinRegions(defaultRig().landmarks, o);
  const double z = 5;  // in front of the eyes (z = -12): w = 1
  const SkinRegion& lid = region(regions, "under lid");
  const double cheekThere = regionWeight(region(regions, "cheek"), lid.centre_x, lid.centre_y);
  EXPECT_GT(cheekThere, 0.05);
  EXPECT_LT(cheekThere, 0.5);
  expectNear(tintAt({lid.centre_x, lid.centre_y, z}, o),
             (glm::dvec3(1.0) + lid.amplitude * lid.direction) *
                 (glm::dvec3(1.0) + o.cheek_red * cheekThere * region(regions, "cheek").direction));
  for (const char* name : {"cheek", "nose bridge", "forehead"}) {
    SCOPED_TRACE(name);
    const SkinRegion& r = region(regions, name);
    expectNear(tintAt({r.centre_x, r.centre_y, z}, o), glm::dvec3(1.0) + r.amplitude * r.direction);
  }
  const SkinRegion& cheek = region(regions, "cheek");
  const SkinRegion& bridge = region(regions, "nose bridge");
  const glm::vec3 c = tintAt({cheek.centre_x, cheek.centre_y, z}, o);
  const glm::vec3 b = tintAt({bridge.centre_x, bridge.centre_y, z}, o);
  EXPECT_NEAR(c.r, 1.05, 1e-6);  // the header's numbers: redder cheeks, paler nose
  EXPECT_NEAR(c.g, 0.97, 1e-6);
  EXPECT_NEAR(b.g, 1.04, 1e-6);
  EXPECT_GT(c.r / c.g, 1.0);
  EXPECT_LT(b.r / b.g, 1.0);
  EXPECT_GT(c.r / c.g, b.r / b.g);
  // The first cheek is on the face's left (+x), beyond the eye; the lid darkens every channel.
  EXPECT_NEAR(cheek.centre_x, 34.65, 1e-9);
  const glm::vec3 under = tintAt({lid.centre_x, lid.centre_y, z}, o);
  EXPECT_LT(under.r, 1.0);
  EXPECT_LT(under.g, 1.0);
  EXPECT_LT(under.b, 1.0);
}

// Past every region's falloff and on the back of the head (w = 0) the skin keeps its
// colour.
TEST(SkinTint, NothingBeyondTheFalloffs) {
  const SkinTintOptions o = noMottle();
  expectNear(tintAt({0, -20, 5}, o), glm::dvec3(1.0));      // between the mouth and the chin, no stubble
  expectNear(tintAt({80, 40, 5}, o), glm::dvec3(1.0));      // past the cheek, beside the face
  expectNear(tintAt({34, 36, -100}, o), glm::dvec3(1.0));   // behind the cheek: the back of the head
  EXPECT_EQ(frontWeight(-47.01, -12), 0.0);
  EXPECT_EQ(frontWeight(-22, -12), 1.0);
  EXPECT_NEAR(frontWeight(-34.5, -12), 0.5, 1e-12);
}

// Stubble is off unless asked; asked, the chin and the upper lip darken by 0.12 times it.
TEST(SkinTint, StubbleOnlyWhenAsked) {
  SkinTintOptions o = noMottle();
  EXPECT_EQ(o.stubble, 0.0);
  const auto& lm = defaultRig().landmarks;
  const glm::vec3 chin(0, 0.5 * (lm.at("chin").y() + lm.at("menton").y()), 5);
  expectNear(tintAt(chin, o), glm::dvec3(1.0));
  o.stubble = 0.5;
  expectNear(tintAt(chin, o), glm::dvec3(1.0) + 0.06 * glm::dvec3(-1, -1, -0.8));
}

// The regions follow the landmarks: a head shifted by t has the tint field shifted by t.
TEST(SkinTint, RegionsFollowTheLandmarks) {
  const SkinTintOptions o = noMottle();
  std::map<std::string, Vec3> moved = defaultRig().landmarks;
  const Vec3 t(7, -5, 3);
  for (auto& [name, p] : moved) p += t;
  for (const glm::vec3 p : {glm::vec3(34, 36, 2), glm::vec3(0, 50, 10), glm::vec3(30, 53, -3), glm::vec3(-10, 100, -8)}) {
    const glm::vec3 a = tintAt(p, o), b = tintAt(p + glm::vec3(t.x(), t.y(), t.z()), o, moved);
    EXPECT_NEAR(a.r, b.r, 1e-6);
    EXPECT_NEAR(a.g, b.g, 1e-6);
    EXPECT_NEAR(a.b, b.b, 1e-6);
  }
  moved.erase("nasion");
  EXPECT_THROW(skinRegions(moved, o), std::invalid_argument);
}

// Value noise: in [-1, 1], continuous, about zero on average, not constant, the same for
// the same seed and not for another.
TEST(SkinTint, MottlingIsDeterministicValueNoise) {
  double sum = 0, squares = 0, worstJump = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const glm::dvec3 q(0.37 * i, 0.11 * i - 40, 0.053 * i + 7);
    const double v = valueNoise(q, 5);
    ASSERT_GE(v, -1.0);
    ASSERT_LE(v, 1.0);
    sum += v, squares += v * v;
    worstJump = std::max(worstJump, std::abs(valueNoise(q + glm::dvec3(1e-4), 5) - v));
    EXPECT_EQ(v, valueNoise(q, 5));
  }
  EXPECT_LT(std::abs(sum / n), 0.1);
  EXPECT_GT(std::sqrt(squares / n), 0.1);
  EXPECT_LT(worstJump, 1e-2);
  int differ = 0;
  for (int i = 0; i < 100; ++i) differ += valueNoise({0.5 + i, 0.5, 0.5}, 5) != valueNoise({0.5 + i, 0.5, 0.5}, 6);
  EXPECT_GT(differ, 90);
}

// Mottling alone stays within 1 +- a_m; everything on, every channel stays within the
// product of the bounds of the factors that can meet, over the head's front and sides.
TEST(SkinTint, ValuesStayInRange) {
  SkinTintOptions mottle;
  mottle.cheek_red = mottle.under_lid_dark = mottle.pale = 0;
  SkinTintOptions all;
  all.stubble = 1;
  std::vector<glm::vec3> grid;
  for (int x = -80; x <= 80; x += 3)
    for (int y = -60; y <= 140; y += 3)
      for (int z : {-60, -20, 0, 20}) grid.emplace_back(x, y, z);
  // The bridge and the forehead overlap (both pale); a cheek overlaps a lid.
  const double lo = (1 - all.cheek_red * 0.6) * (1 - all.under_lid_dark) * (1 - 0.12) * (1 - all.mottle);
  const double hi = (1 + all.cheek_red) * (1 + all.pale) * (1 + all.pale) * (1 + all.mottle);
  const auto& lm = defaultRig().landmarks;
  for (const glm::vec3& t : skinTints(grid, lm, mottle))
    for (int c = 0; c < 3; ++c) {
      ASSERT_GE(t[c], 1 - mottle.mottle - 1e-6);
      ASSERT_LE(t[c], 1 + mottle.mottle + 1e-6);
    }
  for (const glm::vec3& t : skinTints(grid, lm, all))
    for (int c = 0; c < 3; ++c) {
      ASSERT_GE(t[c], lo - 1e-6);
      ASSERT_LE(t[c], hi + 1e-6);
    }
}
