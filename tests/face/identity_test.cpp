// Identities from seeds (face/identity.h): seed 0 is the default face exactly, a seed always
// draws the same person, many seeds stay inside the documented ranges and spread over
// them, and the drawn proportions and lip thickness are the face's own measures.
#include "face/face_model.h"
#include "face/identity.h"
#include "face/measurements.h"
#include "face/mouth_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

using namespace phonoscope::face;

namespace {

// Relative luminance of an sRGB colour (Rec. 709 weights in linear light).
double luminance(const glm::vec3& c) {
  return 0.2126 * srgbToLinear(c.r) + 0.7152 * srgbToLinear(c.g) + 0.0722 * srgbToLinear(c.b);
}

struct Range {
  double low, high, seen_low = 1e300, seen_high = -1e300;
  void see(double x) { seen_low = std::min(seen_low, x), seen_high = std::max(seen_high, x); }
};

}  // namespace

TEST(Identity, SeedZeroIsTheDefaultFaceAndTheMaterialTable) {
  const Identity id = identityFromSeed(0);
  const TriangleMesh a = poseMesh(identityFace(id), {{"jaw", 0.3}});
  const TriangleMesh b = poseMesh(defaultFace(), {{"jaw", 0.3}});
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(identityPalette(id), materialPalette());
  EXPECT_EQ(identityPalette(Identity{}), materialPalette());  // a request's default
  EXPECT_EQ(identityJson(Identity{}), identityJson(id));
}

TEST(Identity, TheSameSeedDrawsTheSamePersonAndOthersDiffer) {
  EXPECT_EQ(identityJson(identityFromSeed(42)), identityJson(identityFromSeed(42)));
  EXPECT_NE(identityJson(identityFromSeed(42)), identityJson(identityFromSeed(43)));
  const TriangleMesh a = poseMesh(identityFace(identityFromSeed(42)), {});
  const TriangleMesh b = poseMesh(identityFace(identityFromSeed(42)), {});
  EXPECT_EQ(a.positions, b.positions);
}

TEST(Identity, ManySeedsStayInTheirRangesAndSpreadOverThem) {
  std::map<std::string, Range> ranges{{"face_width", {0.90, 1.10}},
                                      {"face_length", {0.90, 1.10}},
                                      {"nose_size", {0.85, 1.20}},
                                      {"lip_thickness", {0.75, 1.25}},
                                      {"skin_tone", {0.0, 1.0}}};
  std::set<std::string> irises, hairs;
  const std::set<std::string> dark{"dark brown", "black"};
  for (std::uint64_t seed = 1; seed <= 2000; ++seed) {
    const Identity id = identityFromSeed(seed);
    ranges["face_width"].see(id.proportions.face_width);
    ranges["face_length"].see(id.proportions.face_length);
    ranges["nose_size"].see(id.proportions.nose_size);
    ranges["lip_thickness"].see(id.lip_thickness);
    ranges["skin_tone"].see(id.skin_tone);
    irises.insert(id.iris_name), hairs.insert(id.hair_name);
    if (id.skin_tone > 0.6) {
      EXPECT_TRUE(id.iris_name == "dark brown" || id.iris_name == "brown") << seed << ": " << id.iris_name;
      EXPECT_TRUE(id.hair_name == "black" || id.hair_name == "dark brown") << seed << ": " << id.hair_name;
    }
    for (const glm::vec3& c : {id.skin, id.lip, id.iris, id.hair})
      for (int k = 0; k < 3; ++k) ASSERT_TRUE(c[k] >= 0 && c[k] <= 1) << seed;
  }
  for (const auto& [name, r] : ranges) {
    EXPECT_GE(r.seen_low, r.low) << name;
    EXPECT_LT(r.seen_high, r.high) << name;
    // 2000 uniform draws reach within 1 % of both ends.
    EXPECT_LT(r.seen_low, r.low + 0.01 * (r.high - r.low)) << name;
    EXPECT_GT(r.seen_high, r.high - 0.01 * (r.high - r.low)) << name;
  }
  EXPECT_EQ(irises.size(), 6u);
  EXPECT_EQ(hairs.size(), 6u);
}

TEST(Identity, SkinDarkensWithTheToneAndTheLipsWithTheSkin) {
  double lightest = 1, deepest = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const Identity a = identityFromSeed(seed);
    for (std::uint64_t other = seed + 1; other <= seed + 3; ++other) {
      const Identity b = identityFromSeed(other);
      if (a.skin_tone < b.skin_tone) {
        EXPECT_GT(luminance(a.skin), luminance(b.skin));
        EXPECT_GT(luminance(a.lip), luminance(b.lip));
      }
    }
    EXPECT_LT(luminance(a.lip), luminance(a.skin));
    lightest = std::min(lightest, luminance(a.skin)), deepest = std::max(deepest, luminance(a.skin));
  }
  EXPECT_GT(deepest / lightest, 5.0);  // from the lightest to the deepest tones
}

TEST(Identity, TheFaceHasTheDrawnProportionsAndLips) {
  const Rig standard = defaultRig();
  const MouthMeasures rest = measureMouth(MouthModel(standard), {});
  for (std::uint64_t seed : {3u, 17u, 99u}) {
    const Identity id = identityFromSeed(seed);
    const FaceModel face = identityFace(id);
    const auto& eyes = face.head.landmarks;
    // SPEC 10: pupils 63 mm apart, scaled by the face's width; nasion to chin by its length.
    EXPECT_NEAR((eyes.at("eye_l") - eyes.at("eye_r")).norm(), 63 * id.proportions.face_width, 0.5) << seed;
    const MouthMeasures m = measureMouth(MouthModel(face.rig), {});
    // The mouth's width follows the face's, its outer height the lips' and the face's length.
    EXPECT_NEAR(m.width_mm / rest.width_mm, id.proportions.face_width, 0.03) << seed;
    EXPECT_NEAR(m.outer_height_mm / rest.outer_height_mm, id.lip_thickness * id.proportions.face_length, 0.05)
        << seed;
    EXPECT_NEAR(m.height_mm, 0, 0.05) << seed;  // closed at rest
    EXPECT_NO_THROW(poseMesh(face, {{"jaw", 1}, {"orbicularis_oris", 1}})) << seed;
  }
}

TEST(Identity, SeedsPastTheLargestAreRefused) {
  EXPECT_NO_THROW(identityFromSeed(kMaxSeed));
  EXPECT_THROW(identityFromSeed(kMaxSeed + 1), std::runtime_error);
}

// Stubble, the last draw: six in ten faces shaven (u < 0.6), the rest spread over 0..1
// ((u - 0.6) / 0.4); the default face is shaven; the JSON names it.
TEST(Identity, SixInTenFacesAreShavenTheRestDrawStubble) {
  int shaven = 0;
  double most = 0;
  const int n = 2000;
  for (std::uint64_t seed = 1; seed <= n; ++seed) {
    const double s = identityFromSeed(seed).stubble;
    ASSERT_GE(s, 0.0);
    ASSERT_LE(s, 1.0);
    shaven += s == 0, most = std::max(most, s);
  }
  EXPECT_NEAR(double(shaven) / n, 0.6, 0.035);  // about 3.2 binomial standard deviations
  EXPECT_GT(most, 0.99);
  EXPECT_EQ(Identity{}.stubble, 0.0);
  EXPECT_EQ(identityJson(identityFromSeed(7)).at("stubble").get<double>(), identityFromSeed(7).stubble);
}
