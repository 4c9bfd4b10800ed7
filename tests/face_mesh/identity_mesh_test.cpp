// The faces of drawn identities (face/identity.h) are whole heads like the default one:
// at the extremes of the drawn lip thickness and proportions, the seams stay closed, the
// lips do not cross the skin, the inner parts stay inside and the mouth is shut at rest
// and opens with the jaw.
#include "face/identity.h"
#include "mesh_checks.h"

#include <gtest/gtest.h>

#include <algorithm>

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
