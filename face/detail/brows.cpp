#include "face/detail/brows.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace phonoscope::face {

namespace {

struct Hit {
  glm::vec3 point;
  unsigned triangle;
  float u, v;  // barycentric coordinates of the triangle's second and third vertices
};

// The skin seen along -z from in front at (x, y): the nearest crossing.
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
    best = Hit{p, static_cast<unsigned>(t), u, v};
  }
  return best;
}

constexpr int kStations = 14, kAcross = 5;  // along the brow; across its top
constexpr int kRing = 2 * (kAcross - 1);      // around: top across, then back under

// The skin triangles in front of the brow's region above the eye centred at c.
std::vector<size_t> browRegion(const TriangleMesh& skin, const glm::vec3& c) {
  std::vector<size_t> candidates;
  for (size_t t = 0; t < skin.triangles.size(); ++t) {
    glm::vec3 p = skin.positions[skin.triangles[t].x];
    if (std::abs(p.x - c.x) < 30 && p.y > c.y + 5 && p.y < c.y + 30 && p.z > c.z - 40) candidates.push_back(t);
  }
  return candidates;
}

// The band's rings from the inner end to the outer, anchored on the skin seen from the
// front: the top just proud of the skin (0.5 mm, 0.2 at its edges), the underside sunk
// 0.3 mm into it, so the brow lies on the forehead with a clean outline.
void addBrowRings(const TriangleMesh& skin, const glm::vec3& c, SkinLayer& brows) {
  const float side = c.x > 0 ? 1.f : -1.f;
  const std::vector<size_t> candidates = browRegion(skin, c);
  for (int s = 0; s < kStations; ++s) {
    float t = float(s) / (kStations - 1);                      // inner to outer end
    float x = c.x + side * (-16.f + 31.f * t);
    float mid = c.y + 14.5f + 3.5f * std::sin(float(M_PI) * 0.9f * t) - 1.5f * t;
    float half = 2.9f * (1 - 0.55f * t) * std::sqrt(std::sin(float(M_PI) * (0.08f + 0.88f * t)));
    for (int k = 0; k < kRing; ++k) {
      int a = k < kAcross ? k : kRing - k;  // position across, 0..kAcross-1
      bool top = k < kAcross;
      float y = mid + half * (2.f * a / (kAcross - 1) - 1.f);
      auto hit = frontalHit(skin, candidates, x, y);
      if (!hit) throw std::runtime_error("head: no skin under the brow");
      bool edge = a == 0 || a == kAcross - 1;
      float lift = edge ? 0.2f : (top ? 0.5f : -0.3f);
      const glm::uvec3& tri = skin.triangles[hit->triangle];
      glm::vec3 normal = glm::normalize(glm::cross(skin.positions[tri.y] - skin.positions[tri.x],
                                                   skin.positions[tri.z] - skin.positions[tri.x]));
      brows.anchors.push_back(anchorOnSkin(skin.triangles, skin.positions, hit->triangle, hit->u, hit->v, lift * normal));
      brows.mesh.positions.push_back(hit->point + lift * normal);
      brows.mesh.materials.push_back(Material::Brow);
    }
  }
}

// The band's triangles over rings from vertex `base`, with end caps, wound outward (the
// top of the band faces +z).
void addBrowTriangles(unsigned base, TriangleMesh& brows) {
  auto at = [&](int s, int k) { return base + unsigned(s * kRing + (k % kRing)); };
  std::vector<glm::uvec3> tris;
  for (int s = 0; s + 1 < kStations; ++s)
    for (int k = 0; k < kRing; ++k) {
      tris.emplace_back(at(s, k), at(s + 1, k), at(s + 1, k + 1));
      tris.emplace_back(at(s, k), at(s + 1, k + 1), at(s, k + 1));
    }
  for (int k = 1; k + 1 < kRing; ++k) {  // end caps, fans from the ring's first vertex
    tris.emplace_back(at(0, 0), at(0, k), at(0, k + 1));
    tris.emplace_back(at(kStations - 1, 0), at(kStations - 1, k + 1), at(kStations - 1, k));
  }
  const glm::uvec3& probe = tris[2];
  glm::vec3 n = glm::cross(brows.positions[probe.y] - brows.positions[probe.x],
                           brows.positions[probe.z] - brows.positions[probe.x]);
  if (n.z < 0)
    for (auto& tri : tris) std::swap(tri.y, tri.z);
  brows.triangles.insert(brows.triangles.end(), tris.begin(), tris.end());
}

}  // namespace

SkinLayer buildBrows(const TriangleMesh& skin, const Eyes& eyes) {
  SkinLayer brows;
  for (const Eigen::Vector3d& centre : eyes.centres) {
    const unsigned base = static_cast<unsigned>(brows.mesh.positions.size());
    addBrowRings(skin, glm::vec3(centre.x(), centre.y(), centre.z()), brows);
    addBrowTriangles(base, brows.mesh);
  }
  return brows;
}

}  // namespace phonoscope::face
