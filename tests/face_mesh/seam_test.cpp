// The lip-skin and lip-cavity seams: closed (no boundary edge anywhere, every edge shared by
// exactly two triangles, consistent winding) at several lip tessellations and random mouth
// tensions, and the lips never cross the skin around them.
#include "mesh_checks.h"

#include <gtest/gtest.h>

#include <algorithm>


namespace phonoscope::face::test {
namespace {

const FaceModel& face() {
  static const FaceModel model = defaultFace();
  return model;
}

void expectClosed(const TriangleMesh& mesh, const std::string& what) {
  EdgeCounts c = countEdges(mesh.triangles);
  EXPECT_EQ(c.boundary, 0) << what;
  EXPECT_EQ(c.non_manifold, 0) << what;
  EXPECT_EQ(c.repeated_directed, 0) << what;
  EXPECT_EQ(c.degenerate, 0) << what;
  std::vector<bool> used(mesh.positions.size(), false);
  for (const auto& t : mesh.triangles) used[t.x] = used[t.y] = used[t.z] = true;
  EXPECT_EQ(std::count(used.begin(), used.end(), false), 0) << what << ": unused vertices";
}

TEST(Seam, ClosedAtRestAtEveryTessellation) {
  for (int n : {2, 4, 5, 8, 11, 16}) {
    PoseOptions options;
    options.lip_samples = n;
    expectClosed(poseMesh(face(), {}, options), "n = " + std::to_string(n));
  }
}

TEST(Seam, ClosedForRandomMouthTensions) {
  std::mt19937 rng(7);
  for (int k = 0; k < 10; ++k) {
    Pose pose = randomMouthPose(rng);
    for (int n : {8, 13}) {
      PoseOptions options;
      options.lip_samples = n;
      expectClosed(poseMesh(face(), pose, options), "pose " + std::to_string(k) + ", n = " + std::to_string(n));
    }
  }
}

TEST(Seam, LipsDoNotCrossTheSkinForRandomTensions) {
  std::mt19937 rng(11);
  EXPECT_EQ(lipSkinCrossings(face(), {}, 8), 0u);
  for (int k = 0; k < 6; ++k) {
    Pose pose = randomMouthPose(rng);
    for (int n : {8, 13}) EXPECT_EQ(lipSkinCrossings(face(), pose, n), 0u) << "pose " << k << ", n = " << n;
  }
}

}  // namespace
}  // namespace phonoscope::face::test
