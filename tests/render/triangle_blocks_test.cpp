// The renderer's blocks of triangles (render/detail/triangle_blocks.h) on the default
// face: a permutation of its triangles, one-sided ones first; a box of pixels is given
// every triangle whose projection meets it (found by projecting each triangle), and a
// mouth's box far fewer than all.
#include "render/detail/triangle_blocks.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <tuple>

namespace phonoscope::render {
namespace {

const face::TriangleMesh& restFace() {
  static const face::TriangleMesh mesh = face::poseMesh(test::defaultModel(), face::Pose{});
  return mesh;
}

std::vector<char> twoSidedOf(const face::TriangleMesh& mesh) {
  std::vector<char> out;
  for (face::Material m : mesh.materials) out.push_back(face::materialLook(m).two_sided);
  return out;
}

using Key = std::tuple<unsigned, unsigned, unsigned>;
Key keyOf(const glm::uvec3& t) { return {t.x, t.y, t.z}; }

// The pixel box a triangle's projection covers (as pixelBox widens it).
glm::ivec4 footprint(const glm::uvec3& t, const face::TriangleMesh& mesh, const ViewCamera& c) {
  glm::vec2 lo(1e9f), hi(-1e9f);
  for (int k = 0; k < 3; ++k) {
    const glm::vec4 clip = c.projection * c.view * glm::vec4(mesh.positions[t[k]], 1.f);
    lo = glm::min(lo, glm::vec2(clip) / clip.w), hi = glm::max(hi, glm::vec2(clip) / clip.w);
  }
  return pixelBox({c.x, c.y, c.width, c.height}, lo, hi);
}

bool meets(const glm::ivec4& a, const glm::ivec4& b) {
  return a.z > 0 && a.w > 0 && a.x < b.x + b.z && b.x < a.x + a.z && a.y < b.y + b.w && b.y < a.y + a.w;
}

}  // namespace

TEST(TriangleBlocks, ArePermutationOfTheTrianglesOneSidedFirst) {
  const face::TriangleMesh& mesh = restFace();
  const std::vector<char> two = twoSidedOf(mesh);
  const TriangleBlocks blocks = blockTriangles(mesh.triangles, two, mesh.positions);
  ASSERT_EQ(blocks.triangles.size(), mesh.triangles.size());
  std::multiset<Key> given, drawn;
  for (const glm::uvec3& t : mesh.triangles) given.insert(keyOf(t));
  for (const glm::uvec3& t : blocks.triangles) drawn.insert(keyOf(t));
  EXPECT_EQ(given, drawn);
  std::size_t next = 0;
  bool twoSidedSeen = false;
  for (const TriangleRange& b : blocks.blocks) {
    EXPECT_EQ(b.first, next);
    EXPECT_GT(b.count, 0u);
    EXPECT_LE(b.count, kBlockTriangles);
    next += b.count;
    twoSidedSeen = twoSidedSeen || !b.one_sided;
    EXPECT_FALSE(twoSidedSeen && b.one_sided) << "a one-sided block after a two-sided one";
    for (std::size_t i = b.first; i < b.first + b.count; ++i) {
      const glm::uvec3& t = blocks.triangles[i];
      EXPECT_EQ(!b.one_sided, two[t.x] || two[t.y] || two[t.z]);
    }
  }
  EXPECT_EQ(next, mesh.triangles.size());
  const std::vector<TriangleRange> all = allRanges(blocks);
  ASSERT_EQ(all.size(), 2u);  // the face has both kinds
  EXPECT_EQ(all[0].count + all[1].count, mesh.triangles.size());
}

TEST(TriangleBlocks, ABoxIsGivenEveryTriangleThatMeetsItAndFewOthers) {
  const face::TriangleMesh& mesh = restFace();
  const TriangleBlocks blocks = blockTriangles(mesh.triangles, twoSidedOf(mesh), mesh.positions);
  const std::vector<BlockBounds> bounds = blockBounds(blocks, mesh.positions);
  for (View view : {View::Front, View::ThreeQuarter, View::Side}) {
    RenderOptions o;
    o.view = view;
    const ViewCamera c = viewCameras(o).at(0);
    // The box around the mouth (where a talking face redraws) and boxes across the frame.
    const face::Vec3 lip = test::defaultModel().rig.landmarks.at("upper_lip");
    const glm::vec2 mouth = projectToImage(c, glm::vec3(lip.x(), lip.y(), lip.z()));
    std::vector<glm::ivec4> boxes = {{int(mouth.x) - 60, int(mouth.y) - 30, 120, 90}};
    for (int y = 0; y < c.height; y += 97)
      for (int x = 0; x < c.width; x += 131) boxes.push_back({c.x + x, c.y + y, 40, 30});
    for (std::size_t k = 0; k < boxes.size(); ++k) {
      const std::vector<TriangleRange> ranges =
          rangesInBox(blocks, bounds, c.projection * c.view, {c.x, c.y, c.width, c.height}, boxes[k]);
      std::vector<char> given(blocks.triangles.size());
      std::size_t count = 0;
      for (const TriangleRange& r : ranges) {
        std::fill(given.begin() + long(r.first), given.begin() + long(r.first + r.count), 1);
        count += r.count;
      }
      for (std::size_t i = 0; i < blocks.triangles.size(); ++i) {
        if (meets(footprint(blocks.triangles[i], mesh, c), boxes[k])) {
          ASSERT_TRUE(given[i]) << viewName(view) << " box " << k;
        }
      }
      if (k == 0) {
        EXPECT_LT(count, blocks.triangles.size() / 2) << viewName(view) << ": the mouth's box is given " << count;
        ::testing::Test::RecordProperty(std::string("mouth_box_triangles_") + viewName(view), int(count));
      }
    }
  }
}

}  // namespace phonoscope::render
