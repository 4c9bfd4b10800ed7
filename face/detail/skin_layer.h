// Internal to the face library (face/detail/). A layer carried on the skin (the brows, the
// hair): each of its vertices is anchored to a skin triangle (a, b, c) at barycentric
// coordinates (u, v) and offset in the triangle's own frame,
//
//   p = a + u (b - a) + v (c - a) + l_x e1 + l_y e2 + l_z n,
//   e1 = (b - a) / |b - a|,   n = (b - a) x (c - a) / |(b - a) x (c - a)|,   e2 = n x e1,
//
// so it keeps its height over the skin (l_z along the outward normal) however the skin
// moves under it.
#pragma once

#include "face/mesh.h"

#include <glm/vec3.hpp>

#include <vector>

namespace phonoscope::face {

struct SkinAnchor {
  unsigned triangle = 0;  // in the skin's triangles
  float u = 0, v = 0;     // barycentric coordinates of b and c
  glm::vec3 local{0.f};   // offset in (e1, e2, n)
};

// The layer's mesh at rest and one anchor per vertex.
struct SkinLayer {
  TriangleMesh mesh;
  std::vector<SkinAnchor> anchors;
};

// The anchor of the point at (u, v) on skin triangle `triangle` moved by `offset` (mm, face
// frame), on the skin's triangles at `positions`.
SkinAnchor anchorOnSkin(const std::vector<glm::uvec3>& triangles, const std::vector<glm::vec3>& positions,
                        unsigned triangle, float u, float v, const glm::vec3& offset);

// An anchor's point on the skin's triangles at `positions` (the skin's vertices).
glm::vec3 anchoredPosition(const SkinAnchor& anchor, const std::vector<glm::uvec3>& triangles,
                           const std::vector<glm::vec3>& positions);

}  // namespace phonoscope::face
