#include "face/detail/skin_layer.h"

#include <glm/geometric.hpp>

namespace phonoscope::face {

namespace {

struct Frame {
  glm::vec3 origin, ab, ac, e1, e2, n;
};

Frame frameOf(const glm::uvec3& t, const std::vector<glm::vec3>& positions) {
  Frame f;
  f.origin = positions[t.x], f.ab = positions[t.y] - f.origin, f.ac = positions[t.z] - f.origin;
  f.e1 = glm::normalize(f.ab), f.n = glm::normalize(glm::cross(f.ab, f.ac)), f.e2 = glm::cross(f.n, f.e1);
  return f;
}

}  // namespace

SkinAnchor anchorOnSkin(const std::vector<glm::uvec3>& triangles, const std::vector<glm::vec3>& positions,
                        unsigned triangle, float u, float v, const glm::vec3& offset) {
  const Frame f = frameOf(triangles[triangle], positions);
  return {triangle, u, v, glm::vec3(glm::dot(offset, f.e1), glm::dot(offset, f.e2), glm::dot(offset, f.n))};
}

glm::vec3 anchoredPosition(const SkinAnchor& anchor, const std::vector<glm::uvec3>& triangles,
                           const std::vector<glm::vec3>& positions) {
  const Frame f = frameOf(triangles[anchor.triangle], positions);
  const glm::vec3& l = anchor.local;
  return f.origin + anchor.u * f.ab + anchor.v * f.ac + l.x * f.e1 + l.y * f.e2 + l.z * f.n;
}

}  // namespace phonoscope::face
