#include "face/cavity.h"

#include "face/stitch.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace phonoscope::face {

namespace {

// Rings behind the inner lip line (mm, relative to its centre): how far back, how high the
// upper and lower halves open at the midline, how wide relative to the mouth, how much of
// the lip line's backward curve toward the corners the ring keeps, and how much further
// back it sits at the corners (the cheeks are thick there).
struct Section {
  double back, up, down, width, curve, side;
};
const Section kSections[] = {{3.5, 5, 5, 0.95, 0.9, 4},    {6, 13, 14, 1.0, 0.7, 5},
                             {16, 17, 19, 1.2, 0.35, 4},  {30, 18, 18, 1.35, 0.1, 2},
                             {47, 16, 16, 1.4, 0.0, 0},   {58, 12, 12, 1.15, 0.0, 0}};
constexpr double kPoleBack = 66;

}  // namespace

Cavity buildCavity(const Rig& rig, int m) {
  Cavity cavity;
  cavity.ring_samples = m;
  const int count = 4 * (m - 1), half = 2 * (m - 1);
  const auto& lips = rig.lips;
  const Vec3 centre = lips.control[controlIndex(lips, kUpperRight, 3, 0)];
  const Vec3 l = lips.control[rig.corner_l], r = lips.control[rig.corner_r];
  const double midX = 0.5 * (l.x() + r.x()), halfWidth = 0.5 * (l.x() - r.x());
  auto& mesh = cavity.mesh;
  auto add = [&](const Vec3& p, double jaw, double protrusion, double share) {
    mesh.positions.emplace_back(p.x(), p.y(), p.z());
    cavity.jaw_weight.push_back(jaw);
    cavity.protrusion_weight.push_back(protrusion);
    cavity.muscle_share.push_back(share);
    return static_cast<unsigned>(mesh.positions.size() - 1);
  };
  std::vector<std::vector<unsigned>> rings;
  // The front ring on the inner lip lines, with the lips' weights.
  std::vector<Vec3> front(count);
  std::vector<double> frontJaw(count, 0), frontProtrusion(count, 0);
  for (int k = 0; k < count; ++k) {
    front[k].setZero();
    for (auto [index, w] : ringBlend(lips, k, m, 1)) {
      front[k] += w * lips.control[index];
      frontJaw[k] += w * rig.lip_jaw_weight[index];
      frontProtrusion[k] += w * rig.lip_protrusion_weight[index];
    }
  }
  rings.emplace_back();
  for (int k = 0; k < count; ++k) rings.back().push_back(add(front[k], frontJaw[k], frontProtrusion[k], 1));
  const int sections = static_cast<int>(std::size(kSections));
  for (int j = 0; j < sections; ++j) {
    const Section& s = kSections[j];
    const double blend = std::min(1.0, j / 2.0);  // from the lips' weights to the halves'
    rings.emplace_back();
    for (int k = 0; k < count; ++k) {
      const Vec3& q = front[k];
      double a = std::clamp((q.x() - midX) / halfWidth, -1.0, 1.0);
      bool corner = k == 0 || k == half, upper = k < half;
      double open = std::pow(std::max(1 - std::pow(std::abs(a), 3), 0.0), 0.6);
      Vec3 p{midX + a * halfWidth * s.width,
             centre.y() + (corner ? 0 : (upper ? s.up : -s.down) * open),
             centre.z() - s.back + (q.z() - centre.z()) * s.curve - s.side * a * a};
      double jaw = corner ? 0.5 : (upper ? 0.0 : 1.0);
      rings.back().push_back(add(p, frontJaw[k] + blend * (jaw - frontJaw[k]),
                                 frontProtrusion[k] * std::max(0.0, 1 - (j + 1) / 2.5),
                                 std::clamp(1 - 0.5 * j, 0.0, 1.0)));
    }
  }
  const unsigned pole = add({midX, centre.y() - 2, centre.z() - kPoleBack}, 0.5, 0, 0);
  for (size_t j = 0; j + 1 < rings.size(); ++j)
    for (int k = 0; k < count; ++k) {
      unsigned a = rings[j][k], b = rings[j][(k + 1) % count];
      unsigned c = rings[j + 1][k], d = rings[j + 1][(k + 1) % count];
      mesh.triangles.emplace_back(a, c, d), mesh.triangles.emplace_back(a, d, b);
    }
  for (int k = 0; k < count; ++k)
    mesh.triangles.emplace_back(rings.back()[k], pole, rings.back()[(k + 1) % count]);
  // Face the inside of the bag (the mouth's air), judged at the widest ring.
  const glm::uvec3 probe = mesh.triangles[2 * count * 3 + 1];
  const auto& pos = mesh.positions;
  glm::vec3 inside(midX, centre.y(), centre.z() - kSections[3].back);
  glm::vec3 n = glm::cross(pos[probe.y] - pos[probe.x], pos[probe.z] - pos[probe.x]);
  if (glm::dot(n, inside - pos[probe.x]) < 0)
    for (auto& t : mesh.triangles) std::swap(t.y, t.z);
  cavity.ring = rings[0];
  cavity.ring_forward = hasDirectedEdge(mesh.triangles, cavity.ring[0], cavity.ring[1]);
  cavity.band = rings[1];
  cavity.front_triangles = 2 * count;
  cavity.band_forward = hasDirectedEdge(
      std::vector<glm::uvec3>(mesh.triangles.begin() + count * 2, mesh.triangles.end()), cavity.band[0],
      cavity.band[1]);
  mesh.materials.assign(mesh.positions.size(), Material::Cavity);
  computeNormals(mesh);
  return cavity;
}

}  // namespace phonoscope::face
