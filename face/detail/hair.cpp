#include "face/detail/hair.h"

#include "face/detail/deformer.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <map>
#include <stdexcept>
#include <utility>

namespace phonoscope::face {

namespace {

constexpr float kFull = 6.f, kRamp = 20.f, kUnder = 0.3f;
// How far along a skin edge from its scalp end the hairline may lie: short of the far end,
// so two rim points never meet.
constexpr double kFarthest = 0.9;

// The scalp: the skin triangles whose corners are all above the hairline.
std::vector<size_t> scalpTriangles(const TriangleMesh& skin, double face_length) {
  std::vector<size_t> scalp;
  for (size_t t = 0; t < skin.triangles.size(); ++t) {
    const glm::uvec3& tri = skin.triangles[t];
    bool above = true;
    for (int k = 0; k < 3; ++k) above = above && heightAboveHairline(skin.positions[tri[k]], face_length) > 0;
    if (above) scalp.push_back(t);
  }
  if (scalp.empty()) throw std::runtime_error("head: the skin has no scalp for the hair");
  return scalp;
}

// The scalp's boundary edges, directed as the scalp's triangles run.
std::vector<std::pair<unsigned, unsigned>> rim(const TriangleMesh& skin, const std::vector<size_t>& scalp) {
  std::map<std::pair<unsigned, unsigned>, int> directed;
  for (size_t t : scalp) {
    const glm::uvec3& tri = skin.triangles[t];
    for (auto [a, b] : {std::pair{tri.x, tri.y}, std::pair{tri.y, tri.z}, std::pair{tri.z, tri.x}}) ++directed[{a, b}];
  }
  std::vector<std::pair<unsigned, unsigned>> edges;
  for (const auto& [edge, count] : directed)
    if (!directed.count({edge.second, edge.first})) edges.push_back(edge);
  return edges;
}

// A point on the skin: a triangle and the weights of its three corners.
struct SkinPoint {
  size_t triangle = 0;
  glm::vec3 weights{0.f};

  glm::vec3 of(const TriangleMesh& skin, const std::vector<glm::vec3>& values) const {
    const glm::uvec3& tri = skin.triangles[triangle];
    return weights.x * values[tri.x] + weights.y * values[tri.y] + weights.z * values[tri.z];
  }
};

// Where the hairline H = 0 crosses the nearest of the skin edges from scalp vertex `v` to a
// vertex off the scalp, among the skin triangles `around` v.
SkinPoint onHairline(const TriangleMesh& skin, double face_length, unsigned v, const std::vector<size_t>& around) {
  const double hv = heightAboveHairline(skin.positions[v], face_length);
  SkinPoint best;
  double nearest = 1e30;
  for (size_t t : around) {
    const glm::uvec3& tri = skin.triangles[t];
    const int kv = tri.x == v ? 0 : tri.y == v ? 1 : 2;
    for (int k = 0; k < 3; ++k) {
      const double hu = heightAboveHairline(skin.positions[tri[k]], face_length);
      if (hu > 0) continue;
      const double s = std::clamp(hv / (hv - hu), 0.0, kFarthest);
      const double along = s * glm::length(skin.positions[tri[k]] - skin.positions[v]);
      if (along >= nearest) continue;
      nearest = along;
      best.triangle = t;
      best.weights = glm::vec3(0.f);
      best.weights[kv] = float(1 - s);
      best.weights[k] = float(s);
    }
  }
  return best;
}

// Per scalp vertex, its place on the skin: the vertex itself inside the scalp, the
// hairline's crossing at the scalp's edge.
std::map<unsigned, SkinPoint> placeOnScalp(const TriangleMesh& skin, double face_length,
                                           const std::vector<size_t>& scalp,
                                           const std::vector<std::pair<unsigned, unsigned>>& edges) {
  std::map<unsigned, SkinPoint> place;
  for (size_t t : scalp)
    for (int k = 0; k < 3; ++k) {
      SkinPoint corner{t, glm::vec3(0.f)};
      corner.weights[k] = 1.f;
      place.emplace(skin.triangles[t][k], corner);
    }
  std::map<unsigned, std::vector<size_t>> around;  // rim vertex: the skin triangles at it
  for (const auto& e : edges) around[e.first];
  for (size_t t = 0; t < skin.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      if (auto it = around.find(skin.triangles[t][k]); it != around.end()) it->second.push_back(t);
  for (const auto& [v, triangles] : around) place[v] = onHairline(skin, face_length, v, triangles);
  return place;
}

}  // namespace

double heightAboveHairline(const glm::vec3& p, double face_length) {
  const double z = p.z;
  const double h = 128 - 48 * smoothstep(-45, -105, z) - 50 * smoothstep(-130, -175, z);
  return p.y - face_length * h;
}

SkinLayer buildHair(const TriangleMesh& skin, double face_length) {
  const std::vector<size_t> scalp = scalpTriangles(skin, face_length);
  const std::vector<std::pair<unsigned, unsigned>> edges = rim(skin, scalp);
  const std::map<unsigned, SkinPoint> place = placeOnScalp(skin, face_length, scalp, edges);
  std::vector<glm::vec3> hairline;
  for (const auto& e : edges) hairline.push_back(place.at(e.first).of(skin, skin.positions));
  SkinLayer hair;
  auto add = [&](const SkinPoint& at, float lift) {
    const glm::vec3 offset = lift * glm::normalize(at.of(skin, skin.normals));
    hair.anchors.push_back(
        anchorOnSkin(skin.triangles, skin.positions, unsigned(at.triangle), at.weights.y, at.weights.z, offset));
    hair.mesh.positions.push_back(at.of(skin, skin.positions) + offset);
    hair.mesh.materials.push_back(Material::Hair);
    return unsigned(hair.mesh.positions.size() - 1);
  };
  std::map<unsigned, unsigned> outer, inner;
  for (const auto& [v, at] : place) {
    float d = 1e9f;
    for (const glm::vec3& h : hairline) d = std::min(d, glm::length(at.of(skin, skin.positions) - h));
    outer[v] = add(at, 1.f + (kFull - 1.f) * float(smoothstep(0, kRamp, d)));
    inner[v] = add(at, -kUnder);
  }
  auto& tris = hair.mesh.triangles;
  for (size_t t : scalp) {
    const glm::uvec3& s = skin.triangles[t];
    tris.emplace_back(outer[s.x], outer[s.y], outer[s.z]);
    tris.emplace_back(inner[s.x], inner[s.z], inner[s.y]);  // facing into the head
  }
  for (const auto& [a, b] : edges) {  // the rim: outside the scalp's edge a -> b
    tris.emplace_back(outer[b], outer[a], inner[a]);
    tris.emplace_back(outer[b], inner[a], inner[b]);
  }
  return hair;
}

}  // namespace phonoscope::face
