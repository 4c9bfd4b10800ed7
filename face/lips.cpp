#include "face/lips.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace phonoscope::face {

namespace {

using Weights = std::vector<std::pair<int, long long>>;  // control index, weight * 2^40

// A sample is identified by the control points it blends, so samples on shared
// boundaries (the same control indices with the same weights) merge into one vertex.
Weights sampleKey(const LipPatches& lips, int patch, double u, double v) {
  auto bu = bernstein(u), bv = bernstein(v);
  std::map<int, double> sum;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i)
      if (bu[i] * bv[j] != 0) sum[controlIndex(lips, patch, j, i)] += bu[i] * bv[j];
  Weights key;
  for (auto [index, w] : sum) key.emplace_back(index, std::llround(w * 1099511627776.0));
  return key;
}

}  // namespace

LipSurface tessellateLips(const LipPatches& lips, const std::vector<Eigen::Vector3d>& control, int n) {
  if (n < 2) throw std::runtime_error("lip tessellation needs at least 2 samples per side");
  LipSurface out;
  std::map<Weights, unsigned> vertexOf;
  std::vector<std::vector<unsigned>> grid(4, std::vector<unsigned>(n * n));
  for (int p = 0; p < 4; ++p)
    for (int b = 0; b < n; ++b)
      for (int a = 0; a < n; ++a) {
        double u = double(a) / (n - 1), v = double(b) / (n - 1);
        auto [it, fresh] = vertexOf.emplace(sampleKey(lips, p, u, v),
                                            static_cast<unsigned>(out.mesh.positions.size()));
        if (fresh) {
          Eigen::Vector3d x = evaluatePatch<double>(lips, control.data(), p, u, v);
          out.mesh.positions.emplace_back(x.x(), x.y(), x.z());
          out.mesh.materials.push_back(Material::Lip);
        }
        grid[p][b * n + a] = it->second;
      }
  // Triangles, oriented away from a point inside the mouth behind the lips.
  glm::vec3 inside(0.f);
  for (const auto& x : out.mesh.positions) inside += x / float(out.mesh.positions.size());
  inside.z -= 15.f;
  for (int p = 0; p < 4; ++p)
    for (int b = 0; b + 1 < n; ++b)
      for (int a = 0; a + 1 < n; ++a) {
        unsigned q[4] = {grid[p][b * n + a], grid[p][b * n + a + 1], grid[p][(b + 1) * n + a + 1],
                         grid[p][(b + 1) * n + a]};
        for (glm::uvec3 t : {glm::uvec3(q[0], q[1], q[2]), glm::uvec3(q[0], q[2], q[3])}) {
          if (t.x == t.y || t.y == t.z || t.x == t.z) continue;
          const auto& pos = out.mesh.positions;
          glm::vec3 normal = glm::cross(pos[t.y] - pos[t.x], pos[t.z] - pos[t.x]);
          glm::vec3 centre = (pos[t.x] + pos[t.y] + pos[t.z]) / 3.f;
          if (glm::dot(normal, centre - inside) < 0) std::swap(t.y, t.z);
          out.mesh.triangles.push_back(t);
        }
      }
  computeNormals(out.mesh);
  // Boundary loops: v = 0 around the mouth, v = 1 along each lip's inner line.
  auto row = [&](int patch, int b, bool towardCorner) {
    std::vector<unsigned> r;
    for (int k = 0; k < n; ++k) r.push_back(grid[patch][b * n + (towardCorner ? k : n - 1 - k)]);
    return r;
  };
  auto join = [](std::vector<unsigned> a, const std::vector<unsigned>& b) {
    a.insert(a.end(), b.begin() + 1, b.end());
    return a;
  };
  std::vector<unsigned> upper = join(row(kUpperRight, 0, false), row(kUpperLeft, 0, true));
  std::vector<unsigned> lower = join(row(kLowerLeft, 0, false), row(kLowerRight, 0, true));
  out.outer_ring = upper;
  out.outer_ring.insert(out.outer_ring.end(), lower.begin() + 1, lower.end() - 1);
  out.inner_upper = join(row(kUpperRight, n - 1, false), row(kUpperLeft, n - 1, true));
  out.inner_lower = join(row(kLowerRight, n - 1, false), row(kLowerLeft, n - 1, true));
  return out;
}

}  // namespace phonoscope::face
