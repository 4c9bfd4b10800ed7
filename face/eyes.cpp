#include "face/eyes.h"

#include <Eigen/Geometry>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace phonoscope::face {

namespace {

using V = Eigen::Vector3d;

glm::vec3 toGlm(const V& v) { return glm::vec3(v.x(), v.y(), v.z()); }
V toEigen(const glm::vec3& v) { return V(v.x, v.y, v.z); }

// Rings of a sphere at polar angles from the front pole, with a pole at each end; each
// ring's material, and triangles wound outward.
void sphere(const V& centre, const Eigen::Matrix3d& frame, double radius,
            const std::vector<std::pair<double, Material>>& rings, Material back, int segments,
            TriangleMesh& mesh) {
  auto add = [&](double polar, double azimuth, Material m) {
    V local(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), std::cos(polar));
    mesh.positions.push_back(toGlm(centre + frame * (radius * local)));
    mesh.materials.push_back(m);
  };
  add(0, 0, rings.front().second);
  for (const auto& [polar, m] : rings)
    for (int s = 0; s < segments; ++s) add(polar, 2 * M_PI * s / segments, m);
  add(M_PI, 0, back);
  const unsigned last = static_cast<unsigned>(mesh.positions.size() - 1);
  auto at = [&](size_t ring, int s) { return unsigned(1 + ring * segments + (s % segments)); };
  for (int s = 0; s < segments; ++s) {
    mesh.triangles.emplace_back(0, at(0, s), at(0, s + 1));
    for (size_t r = 0; r + 1 < rings.size(); ++r) {
      mesh.triangles.emplace_back(at(r, s), at(r + 1, s), at(r + 1, s + 1));
      mesh.triangles.emplace_back(at(r, s), at(r + 1, s + 1), at(r, s + 1));
    }
    mesh.triangles.emplace_back(at(rings.size() - 1, s), last, at(rings.size() - 1, s + 1));
  }
}

}  // namespace

TriangleMesh eyeball(const V& centre, const V& focus, double pupil, const EyeballOptions& o) {
  const double r = o.radius, edge = 0.4 * M_PI / 180;  // crisp material edges: thin bands
  double pupilAngle = std::asin(std::min((o.pupil_min_mm + std::clamp(pupil, 0.0, 1.0) *
                                                                (o.pupil_max_mm - o.pupil_min_mm)) / r, 0.9));
  double irisAngle = std::asin(std::min(o.iris_radius / r, 0.95));
  std::vector<std::pair<double, Material>> rings = {
      {pupilAngle * 0.5, Material::Pupil}, {pupilAngle, Material::Pupil},
      {pupilAngle + edge, Material::Iris}, {0.5 * (pupilAngle + irisAngle), Material::Iris},
      {irisAngle, Material::Iris},         {irisAngle + edge, Material::Sclera}};
  const int back = 6;
  for (int k = 1; k < back; ++k)
    rings.emplace_back(irisAngle + edge + (M_PI - irisAngle - edge) * k / back, Material::Sclera);
  V gaze = focus - centre;
  const double turn = std::atan2(gaze.head<2>().norm(), gaze.z()), limit = o.max_turn_deg * M_PI / 180;
  if (turn > limit && gaze.head<2>().norm() > 1e-9)  // turned as far as the eye goes toward the focus
    gaze = V(gaze.x(), gaze.y(), 0).normalized() * std::sin(limit) + V::UnitZ() * std::cos(limit);
  Eigen::Matrix3d frame = gaze.norm() > 1e-9
                              ? Eigen::Quaterniond::FromTwoVectors(V::UnitZ(), gaze).toRotationMatrix()
                              : Eigen::Matrix3d::Identity();
  TriangleMesh mesh;
  sphere(centre, frame, r, rings, Material::Sclera, o.segments, mesh);
  computeNormals(mesh);
  return mesh;
}

void closeLid(const EyeOpening& eye, const V& centre, double blink, std::vector<glm::vec3>& skin) {
  if (blink <= 0) return;
  // Per margin column: the turn about the x axis through the eye centre that takes the
  // upper margin onto the lower, and what is left over (zero at rest).
  const size_t columns = eye.upper.size();
  std::vector<double> angle(columns, 0);
  std::vector<V> rest(columns, V::Zero());
  auto turn = [&](const V& p, double a) -> V {
    return centre + Eigen::AngleAxisd(a, V::UnitX()) * (p - centre);
  };
  for (size_t j = 0; j < columns; ++j) {
    V u = toEigen(skin[eye.upper[j]]) - centre, l = toEigen(skin[eye.lower[j]]) - centre;
    angle[j] = std::remainder(std::atan2(l.z(), l.y()) - std::atan2(u.z(), u.y()), 2 * M_PI);
    rest[j] = toEigen(skin[eye.lower[j]]) - turn(toEigen(skin[eye.upper[j]]), angle[j]);
  }
  for (size_t i = 0; i < eye.lid.size(); ++i) {
    int j = eye.lid_column[i];
    double w = eye.lid_weight[i];
    V p = turn(toEigen(skin[eye.lid[i]]), blink * w * angle[j]) + (w == 1 ? V(blink * rest[j]) : V::Zero());
    skin[eye.lid[i]] = toGlm(p);
  }
}

void addSocketLining(const V& centre, const std::vector<unsigned>& upper,
                     const std::vector<unsigned>& lower, bool skin_forward, double radius,
                     TriangleMesh& mesh) {
  std::vector<unsigned> loop = upper;
  loop.insert(loop.end(), lower.rbegin() + 1, lower.rend() - 1);
  const int n = static_cast<int>(loop.size()), rings = 4;
  const V back(0, 0, -1);
  std::vector<std::vector<unsigned>> ring = {loop};
  for (int k = 1; k <= rings; ++k) {
    std::vector<unsigned> next;
    double f = double(k) / (rings + 1);
    for (unsigned v : loop) {
      V u = (toEigen(mesh.positions[v]) - centre).normalized();
      double omega = std::acos(std::clamp(u.dot(back), -1.0, 1.0));
      V d = std::sin(omega) > 1e-6
                ? (std::sin((1 - f) * omega) * u + std::sin(f * omega) * back) / std::sin(omega)
                : back;
      next.push_back(static_cast<unsigned>(mesh.positions.size()));
      mesh.positions.push_back(toGlm(centre + radius * d.normalized()));
      mesh.materials.push_back(Material::Lip);
    }
    ring.push_back(next);
  }
  const unsigned pole = static_cast<unsigned>(mesh.positions.size());
  mesh.positions.push_back(toGlm(centre + radius * back));
  mesh.materials.push_back(Material::Lip);
  std::vector<glm::uvec3> tris;
  for (int k = 0; k < rings; ++k)
    for (int i = 0; i < n; ++i) {
      unsigned a = ring[k][i], b = ring[k][(i + 1) % n], c = ring[k + 1][i], d = ring[k + 1][(i + 1) % n];
      tris.emplace_back(a, c, d), tris.emplace_back(a, d, b);
    }
  for (int i = 0; i < n; ++i) tris.emplace_back(ring[rings][i], pole, ring[rings][(i + 1) % n]);
  // As wound, the lining runs back along the margin loop, as it must where the skin runs
  // forward along it.
  if (!skin_forward)
    for (auto& t : tris) std::swap(t.y, t.z);
  mesh.triangles.insert(mesh.triangles.end(), tris.begin(), tris.end());
}

}  // namespace phonoscope::face
