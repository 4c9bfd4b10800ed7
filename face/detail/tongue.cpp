#include "face/detail/tongue.h"

#include "face/detail/deformer.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <utility>

namespace phonoscope::face {

namespace {

// At rest (mm, from the inner lip line's centre): the tongue's front 14 mm behind the lip
// line and 5 mm below it (behind the lower incisors' lingual face, under their edges), its
// dorsum a flattened half-ovoid 21 mm either side, 24 mm long from its middle.
const Vec3 kCentre{0, -8.5, -36};
const Vec3 kRadii{21, 7.5, 22};
// Where the tip goes: up to the alveolar ridge behind the upper incisors; forward to the
// incisal edges' front, in the gap kTongueOutJaw opens between them (the tip showing).
const Vec3 kTipUp{0, 11.5, 1.5};
const Vec3 kTipOut{0, 10.2, 12};
constexpr int kRings = 12, kSegments = 16;  // along the length, around it

// The point of the ovoid at polar angle a from the tip (0) to the root (pi), around by b;
// the underside flattened (it lies on the floor of the mouth).
Vec3 ovoid(const Vec3& centre, double a, double b) {
  const double across = std::sin(a) * std::cos(b), up = std::sin(a) * std::sin(b);
  const double flat = up < 0 ? 0.35 : 1.0;
  return centre + Vec3{kRadii.x() * across, kRadii.y() * up * flat, kRadii.z() * std::cos(a)};
}

// The mesh of rings about the long axis, closed by a vertex at each end, wound outward.
TriangleMesh ovoidMesh(const Vec3& centre) {
  TriangleMesh mesh;
  auto add = [&](const Vec3& p) {
    mesh.positions.emplace_back(p.x(), p.y(), p.z());
    mesh.materials.push_back(Material::Tongue);
  };
  add(ovoid(centre, 0, 0));
  for (int r = 1; r < kRings; ++r)
    for (int k = 0; k < kSegments; ++k) add(ovoid(centre, M_PI * r / kRings, 2 * M_PI * k / kSegments));
  add(ovoid(centre, M_PI, 0));
  auto at = [](int r, int k) { return unsigned(1 + (r - 1) * kSegments + k % kSegments); };
  const unsigned last = unsigned(mesh.positions.size() - 1);
  for (int k = 0; k < kSegments; ++k) {
    mesh.triangles.emplace_back(0, at(1, k + 1), at(1, k));
    for (int r = 1; r + 1 < kRings; ++r) {
      mesh.triangles.emplace_back(at(r, k), at(r, k + 1), at(r + 1, k + 1));
      mesh.triangles.emplace_back(at(r, k), at(r + 1, k + 1), at(r + 1, k));
    }
    mesh.triangles.emplace_back(at(kRings - 1, k), at(kRings - 1, k + 1), last);
  }
  return mesh;
}

// The rest shape with its front moved by `tip` (w^2 of it, w the share toward the tip).
TriangleMesh moved(const TriangleMesh& rest, const Vec3& centre, const Vec3& tip) {
  TriangleMesh out = rest;
  for (glm::vec3& p : out.positions) {
    const double w = smoothstep(centre.z(), centre.z() + kRadii.z(), p.z);
    p += glm::vec3(tip.x(), tip.y(), tip.z()) * float(w * w);
  }
  computeNormals(out);
  return out;
}

}  // namespace

Tongue buildTongue(const Rig& rig) {
  const Vec3 line = rig.lips.control[controlIndex(rig.lips, kUpperRight, 3, 0)];  // inner line centre
  const Vec3 l = rig.lips.control[rig.corner_l], r = rig.lips.control[rig.corner_r];
  const Vec3 centre = Vec3{0.5 * (l.x() + r.x()), line.y(), line.z()} + kCentre;
  Tongue tongue;
  tongue.rest = ovoidMesh(centre);
  // Outward winding, judged at the tip's first triangle.
  const auto& t = tongue.rest.triangles.front();
  const auto& p = tongue.rest.positions;
  if (glm::dot(glm::cross(p[t.y] - p[t.x], p[t.z] - p[t.x]), p[t.x] - glm::vec3(centre.x(), centre.y(), centre.z())) < 0)
    for (auto& tri : tongue.rest.triangles) std::swap(tri.y, tri.z);
  computeNormals(tongue.rest);
  tongue.tip_up = moved(tongue.rest, centre, kTipUp);
  tongue.out = moved(tongue.rest, centre, kTipOut);
  return tongue;
}

}  // namespace phonoscope::face
