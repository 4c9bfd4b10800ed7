// A second head topology (another grid resolution and mouth ring, other proportions) with
// the default rig placed on its own landmarks behaves as the default head does; both heads'
// landmarks lie on their skin.
#include "mesh_checks.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace phonoscope::face::test {
namespace {

HeadOptions otherOptions() {
  HeadOptions o;
  o.mouth_ring_samples = 6;
  o.face_row_step_deg = 2.6;
  o.back_step_deg = 9;
  o.proportions.face_width = 1.08;
  o.proportions.face_length = 0.93;
  o.proportions.nose_size = 1.15;
  return o;
}

const FaceModel& other() {
  static const FaceModel model = makeFace(otherOptions());
  return model;
}

const FaceModel& standard() {
  static const FaceModel model = defaultFace();
  return model;
}

int openEdges(const TriangleMesh& mesh) {
  EdgeCounts c = countEdges(mesh.triangles);
  return c.boundary + c.non_manifold + c.repeated_directed + c.degenerate;
}

TEST(SecondTopology, IsAnotherGridAndShape) {
  EXPECT_NE(other().head.skin.mesh.positions.size(), standard().head.skin.mesh.positions.size());
  EXPECT_EQ(other().head.skin.mouth.ring.size(), 4u * (6 - 1));
  glm::vec3 lo1, hi1, lo2, hi2;
  bounds(standard().head.skin.mesh, lo1, hi1);
  bounds(other().head.skin.mesh, lo2, hi2);
  EXPECT_NEAR((hi2.x - lo2.x) / (hi1.x - lo1.x), 1.08, 0.03);
  const auto& rig = other().rig;
  EXPECT_NEAR((rig.lips.control[rig.corner_l] - rig.lips.control[rig.corner_r]).norm(), 50 * 1.08, 0.5);
}

TEST(HeadOptions, RejectsOutOfRange) {
  HeadOptions o = otherOptions();
  o.mouth_ring_samples = 2;
  EXPECT_THROW(makeFace(o), std::runtime_error);
  o = otherOptions();
  o.face_row_step_deg = 0;
  EXPECT_THROW(makeFace(o), std::runtime_error);
  o = otherOptions();
  o.proportions.nose_size = 2;
  EXPECT_THROW(makeFace(o), std::runtime_error);
}

TEST(SecondTopology, SeamClosedAtRestAndForRandomTensions) {
  for (int n : {4, 6, 8, 16}) {
    PoseOptions options;
    options.lip_samples = n;
    EXPECT_EQ(openEdges(poseMesh(other(), {}, options)), 0) << "n = " << n;
  }
  std::mt19937 rng(5);
  for (int k = 0; k < 6; ++k) {
    Pose pose = randomMouthPose(rng);
    for (int n : {8, 11}) {
      PoseOptions options;
      options.lip_samples = n;
      EXPECT_EQ(openEdges(poseMesh(other(), pose, options)), 0) << "pose " << k << ", n = " << n;
      EXPECT_EQ(lipSkinCrossings(other(), pose, n), 0u) << "pose " << k << ", n = " << n;
    }
  }
}

TEST(SecondTopology, ClosedAtRestOpenWithTheJaw) {
  auto rest = mouthView(other(), {});
  EXPECT_EQ(rest[Material::Cavity] + rest[Material::Teeth], 0);
  auto open = mouthView(other(), {{"jaw", 0.7}});
  EXPECT_GT(open[Material::Cavity], 10);
  EXPECT_GT(open[Material::Teeth], 3);
}

// No skin vertex inside an eyeball, open or shut, whatever the head's proportions.
TEST(Eyes, SkinStaysOutsideTheEyeballs) {
  for (const FaceModel* model : {&standard(), &other()})
    for (const Pose& pose : {Pose{}, Pose{{"blink", 1.0}}, Pose{{"blink", 0.5}, {"frontalis_inner_l", 1.0}}}) {
      PosedFace posed = poseFace(*model, pose);
      for (const Vec3& e : model->head.eyes.centres) {
        const glm::vec3 c(e.x(), e.y(), e.z());
        double nearest = 1e9;
        for (unsigned v = posed.skin.first_vertex; v < posed.skin.end_vertex; ++v)
          nearest = std::min(nearest, double(glm::length(posed.mesh.positions[v] - c)));
        EXPECT_GT(nearest, model->head.eyes.radius + 0.2);
      }
    }
}

// Cavity and teeth stay inside the skin and lips, the teeth inside the cavity, at rest,
// with the jaw wide open and in the expressions of thesis 4.6, on both heads.
TEST(InnerParts, StayInside) {
  std::vector<std::pair<std::string, Pose>> poses = {{"rest", {}}, {"jaw", {{"jaw", 1.0}}}};
  for (const char* name : {"happy", "sad", "angry", "surprise", "fear"}) poses.emplace_back(name, expressionPose(name));
  for (const FaceModel* model : {&standard(), &other()})
    for (const auto& [name, pose] : poses) EXPECT_EQ(innerPartCrossings(*model, pose), 0u) << name;
}

TEST(Landmarks, DefaultHeadCarriesTheDefaultRigsLandmarks) {
  for (const auto& [name, p] : standard().rig.landmarks) {
    ASSERT_TRUE(standard().head.landmarks.count(name)) << name;
    EXPECT_LT((standard().head.landmarks.at(name) - p).norm(), 1e-9) << name;
  }
}

TEST(Landmarks, LieOnTheSkin) {
  for (const FaceModel* model : {&standard(), &other()}) {
    PosedFace posed = poseFace(*model, {});
    for (const char* name : {"nose_tip", "nose_base", "nasion", "chin", "menton"}) {
      const Vec3& p = model->head.landmarks.at(name);
      double d = distanceToSurface(posed.mesh, glm::vec3(p.x(), p.y(), p.z()), posed.skin.first_triangle,
                                   posed.skin.end_triangle);
      EXPECT_LT(d, 2.0) << name;
    }
  }
}

}  // namespace
}  // namespace phonoscope::face::test
