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

// The scalp: the skin triangles whose corners are all hair.
std::vector<size_t> scalpTriangles(const TriangleMesh& skin) {
  std::vector<size_t> scalp;
  for (size_t t = 0; t < skin.triangles.size(); ++t) {
    const glm::uvec3& tri = skin.triangles[t];
    if (skin.materials[tri.x] == Material::Hair && skin.materials[tri.y] == Material::Hair &&
        skin.materials[tri.z] == Material::Hair)
      scalp.push_back(t);
  }
  if (scalp.empty()) throw std::runtime_error("head: the skin has no scalp for the hair");
  return scalp;
}

// The scalp's boundary edges (the hairline), directed as the scalp's triangles run.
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

// Per scalp vertex: its distance (mm) to the nearest vertex of the hairline.
std::map<unsigned, float> distanceToHairline(const TriangleMesh& skin, const std::map<unsigned, std::pair<size_t, int>>& scalp,
                                             const std::vector<std::pair<unsigned, unsigned>>& edges) {
  std::map<unsigned, float> d;
  for (const auto& [v, where] : scalp) {
    float nearest = 1e9f;
    for (const auto& e : edges) nearest = std::min(nearest, glm::length(skin.positions[v] - skin.positions[e.first]));
    d[v] = nearest;
  }
  return d;
}

}  // namespace

SkinLayer buildHair(const TriangleMesh& skin) {
  const std::vector<size_t> scalp = scalpTriangles(skin);
  const std::vector<std::pair<unsigned, unsigned>> edges = rim(skin, scalp);
  std::map<unsigned, std::pair<size_t, int>> corner;  // scalp vertex: a triangle and its corner
  for (size_t t : scalp)
    for (int k = 0; k < 3; ++k) corner.emplace(skin.triangles[t][k], std::pair{t, k});
  const std::map<unsigned, float> d = distanceToHairline(skin, corner, edges);
  SkinLayer hair;
  auto add = [&](unsigned v, float lift) {
    const auto [t, k] = corner.at(v);
    const glm::vec3 offset = lift * skin.normals[v];
    hair.anchors.push_back(anchorOnSkin(skin.triangles, skin.positions, unsigned(t), k == 1 ? 1.f : 0.f,
                                        k == 2 ? 1.f : 0.f, offset));
    hair.mesh.positions.push_back(skin.positions[v] + offset);
    hair.mesh.materials.push_back(Material::Hair);
    return unsigned(hair.mesh.positions.size() - 1);
  };
  std::map<unsigned, unsigned> outer, inner;
  for (const auto& [v, where] : corner) {
    outer[v] = add(v, 1.f + (kFull - 1.f) * float(smoothstep(0, kRamp, d.at(v))));
    inner[v] = add(v, -kUnder);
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
