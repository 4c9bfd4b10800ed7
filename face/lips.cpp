#include "face/lips.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace phonoscope::face {

namespace {

using Grid = std::vector<std::vector<unsigned>>;  // per patch: vertex of sample (a, b) at [b*n+a]

// A blend as a map key: weights rounded to 2^-40, so equal blends merge exactly.
std::vector<std::pair<int, long long>> keyOf(const PatchBlend& blend) {
  std::vector<std::pair<int, long long>> key;
  for (auto [index, w] : blend) key.emplace_back(index, std::llround(w * 1099511627776.0));
  return key;
}

glm::vec3 blendPosition(const PatchBlend& blend, const std::vector<Eigen::Vector3d>& control) {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (auto [index, w] : blend) x += w * control[index];
  return glm::vec3(x.x(), x.y(), x.z());
}

// The n x n samples of each patch as vertices, samples with equal blends merged.
Grid sampleGrid(const LipPatches& lips, int n, std::vector<PatchBlend>& blends) {
  std::map<std::vector<std::pair<int, long long>>, unsigned> vertexOf;
  Grid grid(4, std::vector<unsigned>(n * n));
  for (int p = 0; p < 4; ++p)
    for (int b = 0; b < n; ++b)
      for (int a = 0; a < n; ++a) {
        PatchBlend blend = patchBlend(lips, p, double(a) / (n - 1), double(b) / (n - 1));
        auto [it, fresh] = vertexOf.emplace(keyOf(blend), static_cast<unsigned>(blends.size()));
        if (fresh) blends.push_back(blend);
        grid[p][b * n + a] = it->second;
      }
  return grid;
}

// Two triangles per grid cell (none where merged samples collapse one), oriented away
// from a point inside the mouth, behind the rest lips.
std::vector<glm::uvec3> gridTriangles(const Grid& grid, int n, const std::vector<glm::vec3>& rest) {
  glm::vec3 inside(0.f);
  for (const auto& x : rest) inside += x / float(rest.size());
  inside.z -= 15.f;
  std::vector<glm::uvec3> triangles;
  for (int p = 0; p < 4; ++p)
    for (int b = 0; b + 1 < n; ++b)
      for (int a = 0; a + 1 < n; ++a) {
        unsigned q[4] = {grid[p][b * n + a], grid[p][b * n + a + 1], grid[p][(b + 1) * n + a + 1],
                         grid[p][(b + 1) * n + a]};
        for (glm::uvec3 t : {glm::uvec3(q[0], q[1], q[2]), glm::uvec3(q[0], q[2], q[3])}) {
          if (t.x == t.y || t.y == t.z || t.x == t.z) continue;
          glm::vec3 normal = glm::cross(rest[t.y] - rest[t.x], rest[t.z] - rest[t.x]);
          glm::vec3 centre = (rest[t.x] + rest[t.y] + rest[t.z]) / 3.f;
          if (glm::dot(normal, centre - inside) < 0) std::swap(t.y, t.z);
          triangles.push_back(t);
        }
      }
  return triangles;
}

// Boundary loops: v = 0 around the mouth, v = 1 along each lip's inner line.
void boundaryLoops(const Grid& grid, int n, LipSurface& surface) {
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
  surface.outer_ring = upper;
  surface.outer_ring.insert(surface.outer_ring.end(), lower.begin() + 1, lower.end() - 1);
  surface.inner_upper = join(row(kUpperRight, n - 1, false), row(kUpperLeft, n - 1, true));
  surface.inner_lower = join(row(kLowerRight, n - 1, false), row(kLowerLeft, n - 1, true));
}

// The vermilion's colour by row: the outer boundary (v = 0) is the skin's, so the
// vermilion border is a line, not a halo; the wet inner lip, the rows from v = kWetLine to
// the inner lip line (v = 1, the corners included), is the dark red where the lips meet and
// roll in toward the mouth (the mucosa past the wet-dry line). Seen front-on it is the band
// that rims the opening, so the opening reads the same whether teeth, tongue or the dark
// cavity lie behind it, and a closed mouth reads as one dark line.
constexpr double kWetLine = 0.7;
std::vector<Material> rowMaterials(const Grid& grid, int n, size_t vertices) {
  std::vector<Material> materials(vertices, Material::Lip);
  for (const auto& patch : grid)
    for (int a = 0; a < n; ++a) materials[patch[a]] = Material::Skin;
  for (const auto& patch : grid)
    for (int b = 1; b < n; ++b)
      if (double(b) / (n - 1) >= kWetLine)
        for (int a = 0; a < n; ++a) materials[patch[b * n + a]] = Material::LipLine;
  return materials;
}

}  // namespace

PatchBlend patchBlend(const LipPatches& lips, int patch, double u, double v) {
  std::map<int, double> sum;
  forEachPatchTerm(lips, patch, u, v, [&](int index, double w) {
    if (w != 0) sum[index] += w;
  });
  return PatchBlend(sum.begin(), sum.end());
}

LipTessellation::LipTessellation(const LipPatches& lips, int n) {
  if (n < 2) throw std::runtime_error("lip tessellation needs at least 2 samples per side");
  const Grid grid = sampleGrid(lips, n, blends_);
  std::vector<glm::vec3> rest;
  for (const PatchBlend& blend : blends_) rest.push_back(blendPosition(blend, lips.control));
  topology_.mesh.triangles = gridTriangles(grid, n, rest);
  topology_.mesh.materials = rowMaterials(grid, n, blends_.size());
  boundaryLoops(grid, n, topology_);
}

LipSurface LipTessellation::evaluate(const std::vector<Eigen::Vector3d>& control) const {
  LipSurface out = topology_;
  out.mesh.positions.resize(blends_.size());
  for (size_t k = 0; k < blends_.size(); ++k) out.mesh.positions[k] = blendPosition(blends_[k], control);
  computeNormals(out.mesh);
  return out;
}

}  // namespace phonoscope::face
