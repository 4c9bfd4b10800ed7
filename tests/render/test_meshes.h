// Small meshes of known shape for the render tests: spheres, flat squares, a cup; and the
// default face, built once.
#pragma once

#include "face/face_model.h"
#include "face/mesh.h"
#include "render/render.h"

#include <cmath>
#include <cstdlib>

namespace phonoscope::render::test {

inline const face::FaceModel& defaultModel() {
  static const face::FaceModel model = face::defaultFace();
  return model;
}

// UV sphere, counter-clockwise from outside, outward normals.
inline face::TriangleMesh sphere(glm::vec3 centre, float radius, int rings, face::Material m) {
  face::TriangleMesh s;
  const float pi = 3.14159265f;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j <= 2 * rings; ++j) {
      float theta = pi * i / rings, phi = pi * j / rings;
      glm::vec3 d(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      s.positions.push_back(centre + radius * d);
      s.normals.push_back(d);
      s.materials.push_back(m);
    }
  unsigned row = 2 * rings + 1;
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < 2 * rings; ++j) {
      unsigned a = i * row + j, b = a + 1, c = a + row, d = c + 1;
      s.triangles.push_back({a, b, c});
      s.triangles.push_back({b, d, c});
    }
  return s;
}

// A square facing +z (counter-clockwise seen from +z), turned by `angle` about z.
inline face::TriangleMesh square(glm::vec3 centre, float half, float angle, face::Material m) {
  face::TriangleMesh q;
  float c = std::cos(angle), s = std::sin(angle);
  for (glm::vec2 corner : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
    glm::vec2 r(c * corner.x - s * corner.y, s * corner.x + c * corner.y);
    q.positions.push_back(centre + glm::vec3(half * r, 0.f));
    q.normals.push_back({0, 0, 1});
    q.materials.push_back(m);
  }
  q.triangles = {{0, 1, 2}, {0, 2, 3}};
  return q;
}

// Mean absolute difference per channel value.
inline double meanDifference(const Image& a, const Image& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) sum += std::abs(int(a.rgb[i]) - int(b.rgb[i]));
  return sum / double(a.rgb.size());
}

inline bool isBackground(const Image& im, int x, int y, const RenderOptions& o, int tolerance = 2) {
  const std::uint8_t* p = im.pixel(x, y);
  for (int c = 0; c < 3; ++c)
    if (std::abs(int(p[c]) - int(std::lround(o.background[c] * 255))) > tolerance) return false;
  return true;
}

}  // namespace phonoscope::render::test
