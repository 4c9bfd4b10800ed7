#include "face/eyes_brows.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace phonoscope::face {

namespace {

struct Hit {
  glm::vec3 point, normal;
};

// The skin seen along -z from in front at (x, y): the nearest crossing and its normal.
std::optional<Hit> frontalHit(const TriangleMesh& skin, const std::vector<size_t>& candidates, float x, float y) {
  std::optional<Hit> best;
  for (size_t t : candidates) {
    const auto& tri = skin.triangles[t];
    glm::vec3 a = skin.positions[tri.x], b = skin.positions[tri.y], c = skin.positions[tri.z];
    // Barycentric coordinates of (x, y) in the triangle's frontal projection.
    float det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (std::abs(det) < 1e-9f) continue;
    float u = ((x - a.x) * (c.y - a.y) - (c.x - a.x) * (y - a.y)) / det;
    float v = ((b.x - a.x) * (y - a.y) - (x - a.x) * (b.y - a.y)) / det;
    if (u < 0 || v < 0 || u + v > 1) continue;
    glm::vec3 p = a + u * (b - a) + v * (c - a);
    if (best && best->point.z >= p.z) continue;
    glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    best = Hit{p, n.z < 0 ? -n : n};
  }
  return best;
}

}  // namespace

TriangleMesh buildBrows(const Skin& skin) {
  TriangleMesh brows;
  const int stations = 14, across = 5;
  for (const EyeOpening& eye : skin.eyes) {
    const float side = eye.centre.x() > 0 ? 1.f : -1.f;
    const glm::vec3 c(eye.centre.x(), eye.centre.y(), eye.centre.z());
    std::vector<size_t> candidates;  // skin triangles in front of the brow's region
    for (size_t t = 0; t < skin.mesh.triangles.size(); ++t) {
      glm::vec3 p = skin.mesh.positions[skin.mesh.triangles[t].x];
      if (std::abs(p.x - c.x) < 30 && p.y > c.y + 5 && p.y < c.y + 30 && p.z > c.z - 40) candidates.push_back(t);
    }
    const unsigned base = static_cast<unsigned>(brows.positions.size());
    const int ring = 2 * (across - 1);  // top across, then back under
    for (int s = 0; s < stations; ++s) {
      float t = float(s) / (stations - 1);                      // inner to outer end
      float x = c.x + side * (-16.f + 31.f * t);
      float mid = c.y + 14.5f + 3.5f * std::sin(float(M_PI) * 0.9f * t) - 1.5f * t;
      float half = 2.9f * (1 - 0.55f * t) * std::sqrt(std::sin(float(M_PI) * (0.08f + 0.88f * t)));
      for (int k = 0; k < ring; ++k) {
        int a = k < across ? k : ring - k;  // position across, 0..across-1
        bool top = k < across;
        float y = mid + half * (2.f * a / (across - 1) - 1.f);
        auto hit = frontalHit(skin.mesh, candidates, x, y);
        if (!hit) throw std::runtime_error("head: no skin under the brow");
        bool edge = a == 0 || a == across - 1;
        float lift = edge ? 0.2f : (top ? 1.0f : -0.4f);
        brows.positions.push_back(hit->point + hit->normal * lift);
        brows.materials.push_back(Material::Brow);
      }
    }
    auto at = [&](int s, int k) { return base + unsigned(s * ring + (k % ring)); };
    std::vector<glm::uvec3> tris;
    for (int s = 0; s + 1 < stations; ++s)
      for (int k = 0; k < ring; ++k) {
        tris.emplace_back(at(s, k), at(s + 1, k), at(s + 1, k + 1));
        tris.emplace_back(at(s, k), at(s + 1, k + 1), at(s, k + 1));
      }
    for (int k = 1; k + 1 < ring; ++k) {  // end caps, fans from the ring's first vertex
      tris.emplace_back(at(0, 0), at(0, k), at(0, k + 1));
      tris.emplace_back(at(stations - 1, 0), at(stations - 1, k + 1), at(stations - 1, k));
    }
    // Outward: the top of the band faces +z.
    const glm::uvec3& probe = tris[2];
    glm::vec3 n = glm::cross(brows.positions[probe.y] - brows.positions[probe.x],
                             brows.positions[probe.z] - brows.positions[probe.x]);
    if (n.z < 0)
      for (auto& tri : tris) std::swap(tri.y, tri.z);
    brows.triangles.insert(brows.triangles.end(), tris.begin(), tris.end());
  }
  computeNormals(brows);
  return brows;
}

}  // namespace phonoscope::face
