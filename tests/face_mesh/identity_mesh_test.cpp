// The faces of drawn identities (face/identity.h) are whole heads like the default one:
// at the extremes of the drawn lip thickness and proportions, the seams stay closed, the
// lips do not cross the skin, the inner parts stay inside and the mouth is shut at rest
// and opens with the jaw.
#include "face/identity.h"
#include "mesh_checks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace phonoscope::face::test {
namespace {

// Among seeds 1..300: the thinnest and the thickest lips, the narrowest and the longest face.
std::vector<Identity> extremes() {
  std::vector<Identity> all;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) all.push_back(identityFromSeed(seed));
  const auto by = [&](auto key) {
    return std::minmax_element(all.begin(), all.end(), [&](const Identity& a, const Identity& b) { return key(a) < key(b); });
  };
  const auto lips = by([](const Identity& i) { return i.lip_thickness; });
  const auto width = by([](const Identity& i) { return i.proportions.face_width; });
  const auto length = by([](const Identity& i) { return i.proportions.face_length; });
  return {*lips.first, *lips.second, *width.first, *length.second};
}

const std::vector<std::pair<Identity, FaceModel>>& faces() {
  static const std::vector<std::pair<Identity, FaceModel>> made = [] {
    std::vector<std::pair<Identity, FaceModel>> m;
    for (const Identity& id : extremes()) m.emplace_back(id, identityFace(id));
    return m;
  }();
  return made;
}

std::string named(const Identity& id) {
  return "identity " + std::to_string(id.seed) + " (lips " + std::to_string(id.lip_thickness) + ", width " +
         std::to_string(id.proportions.face_width) + ", length " + std::to_string(id.proportions.face_length) + ")";
}

TEST(IdentityFaces, SeamsClosedAndLipsClearOfTheSkin) {
  std::mt19937 rng(3);
  std::vector<Pose> poses{{}, {{"jaw", 1.0}}};
  for (int k = 0; k < 3; ++k) poses.push_back(randomMouthPose(rng));
  for (const auto& [id, face] : faces())
    for (std::size_t k = 0; k < poses.size(); ++k) {
      const EdgeCounts c = countEdges(poseMesh(face, poses[k]).triangles);
      EXPECT_EQ(c.boundary + c.non_manifold + c.repeated_directed + c.degenerate, 0) << named(id) << ", pose " << k;
      EXPECT_EQ(lipSkinCrossings(face, poses[k], 8), 0u) << named(id) << ", pose " << k;
    }
}

TEST(IdentityFaces, InnerPartsStayInside) {
  for (const auto& [id, face] : faces())
    for (const Pose& pose : {Pose{}, Pose{{"jaw", 1.0}}, expressionPose("happy")})
      EXPECT_EQ(innerPartCrossings(face, pose), 0u) << named(id);
}

TEST(IdentityFaces, ShutAtRestOpenWithTheJaw) {
  for (const auto& [id, face] : faces()) {
    const std::map<Material, int> rest = mouthView(face, {}), open = mouthView(face, {{"jaw", 0.6}});
    const auto count = [](const std::map<Material, int>& seen, Material m) { return seen.count(m) ? seen.at(m) : 0; };
    EXPECT_EQ(count(rest, Material::Cavity), 0) << named(id);
    EXPECT_GT(count(open, Material::Cavity) + count(open, Material::Teeth), 10) << named(id);
  }
}

}  // namespace
}  // namespace phonoscope::face::test

namespace phonoscope::face::test {
namespace {

// The skin's tint (face/skin_tint.h) is computed once, on the rest head, and copied by
// posing: every pose of a face carries the same tints, its skin vertices the rest skin's
// own and every other part 1.
TEST(IdentityMesh, SkinTintsAreTheRestSkinsCarriedThroughPosing) {
  for (const std::uint64_t seed : {0, 5}) {
    SCOPED_TRACE("identity " + std::to_string(seed));
    const FaceModel face = identityFace(identityFromSeed(seed));
    const std::vector<glm::vec3>& rest = face.head.skin.mesh.skin_tints;
    ASSERT_EQ(rest.size(), face.head.skin.mesh.positions.size());
    const PosedFace still = poseFace(face, {});
    const PosedFace open = poseFace(face, {{"jaw", 0.6}, {"zygomatic_major_l", 0.5}});
    ASSERT_EQ(still.mesh.skin_tints.size(), still.mesh.positions.size());
    EXPECT_EQ(still.mesh.skin_tints, open.mesh.skin_tints);
    std::vector<glm::vec3> skin(still.mesh.skin_tints.begin() + still.skin.first_vertex,
                                still.mesh.skin_tints.begin() + still.skin.end_vertex);
    std::vector<glm::vec3> restSorted = rest;  // the ring merged into the lips' is the lips'
    const auto byValue = [](const glm::vec3& a, const glm::vec3& b) {
      return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
    };
    std::sort(skin.begin(), skin.end(), byValue), std::sort(restSorted.begin(), restSorted.end(), byValue);
    EXPECT_TRUE(std::includes(restSorted.begin(), restSorted.end(), skin.begin(), skin.end(), byValue));
    int tinted = 0;
    for (unsigned v = 0; v < still.mesh.positions.size(); ++v) {
      const bool onSkin = v >= still.skin.first_vertex && v < still.skin.end_vertex;
      if (!onSkin) {
        EXPECT_EQ(still.mesh.skin_tints[v], glm::vec3(1.f)) << v;
      }
      tinted += onSkin && still.mesh.skin_tints[v] != glm::vec3(1.f);
    }
    EXPECT_GT(tinted, int(skin.size()) / 2);  // the mottling reaches the whole skin
  }
}

// A drawn stubble darkens the chin of that face only; the default face is shaven. Over the
// chin landmark the chin's region weighs about 0.88 (half a sigma from its centre), so a
// stubble over 0.5 darkens green by over 5 %, the mottling moving it by 1.75 % at most.
TEST(IdentityMesh, StubbleDarkensTheChinOfFacesThatDrawIt) {
  EXPECT_EQ(identityFromSeed(0).stubble, 0.0);
  std::uint64_t bearded = 0, shaven = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const double stubble = identityFromSeed(seed).stubble;
    if (!bearded && stubble > 0.5) bearded = seed;
    if (!shaven && stubble == 0) shaven = seed;
  }
  ASSERT_TRUE(bearded && shaven);
  const auto chinShade = [](std::uint64_t seed) {
    const FaceModel face = identityFace(identityFromSeed(seed));
    const Vec3 chin = face.head.landmarks.at("chin");
    const TriangleMesh& skin = face.head.skin.mesh;
    double sum = 0;
    int n = 0;
    for (std::size_t v = 0; v < skin.positions.size(); ++v)
      if (std::abs(skin.positions[v].x - chin.x()) < 8 && std::abs(skin.positions[v].y - chin.y()) < 5 &&
          skin.positions[v].z > chin.z() - 10)
        sum += skin.skin_tints[v].g, ++n;
    EXPECT_GT(n, 3);
    return sum / n;
  };
  EXPECT_LT(chinShade(bearded), 0.97);
  EXPECT_GT(chinShade(shaven), 0.97);
}

}  // namespace
}  // namespace phonoscope::face::test
