#include "face/detail/lip_binding.h"

#include "face/detail/deformer.h"

#include <algorithm>
#include <cmath>

namespace phonoscope::face {

namespace {

constexpr int kSamples = 25;                // per patch side, for the starting guess
constexpr double kWrongSidePenalty_mm = 4;  // added to the distance of a patch facing away

// dS/du and dS/dv of a patch at rest, by central differences in the parameters.
void tangents(const LipPatches& lips, int patch, double u, double v, Eigen::Vector3d& du, Eigen::Vector3d& dv) {
  const double h = 1e-4;
  const Eigen::Vector3d* c = lips.control.data();
  const double u0 = std::max(0.0, u - h), u1 = std::min(1.0, u + h);
  const double v0 = std::max(0.0, v - h), v1 = std::min(1.0, v + h);
  du = (evaluatePatch(lips, c, patch, u1, v) - evaluatePatch(lips, c, patch, u0, v)) / (u1 - u0);
  dv = (evaluatePatch(lips, c, patch, u, v1) - evaluatePatch(lips, c, patch, u, v0)) / (v1 - v0);
}

}  // namespace

PatchProjector::PatchProjector(const LipPatches& lips) : lips_(lips) {
  Eigen::Vector3d inside = Eigen::Vector3d::Zero();  // as LipTessellation orients its triangles
  for (const auto& c : lips.control) inside += c / double(lips.control.size());
  inside.z() -= 15;
  for (int p = 0; p < 4; ++p)
    for (int b = 0; b < kSamples; ++b)
      for (int a = 0; a < kSamples; ++a) {
        const double u = double(a) / (kSamples - 1), v = double(b) / (kSamples - 1);
        Eigen::Vector3d du, dv;
        tangents(lips, p, u, v, du, dv);
        Eigen::Vector3d x = evaluatePatch(lips, lips.control.data(), p, u, v), n = du.cross(dv);
        if (n.dot(x - inside) < 0) n = -n;
        samples_.push_back({p, u, v, x, n.normalized()});
      }
}

// Gauss-Newton on |S(u, v) - x|^2 in the start's patch, the parameters kept in 0..1.
PatchPoint PatchProjector::refine(const Sample& start, const Eigen::Vector3d& point) const {
  double u = start.u, v = start.v;
  for (int iteration = 0; iteration < 6; ++iteration) {
    Eigen::Vector3d du, dv;
    tangents(lips_, start.patch, u, v, du, dv);
    const Eigen::Vector3d r = point - evaluatePatch(lips_, lips_.control.data(), start.patch, u, v);
    Eigen::Matrix2d normal;
    normal << du.dot(du), du.dot(dv), du.dot(dv), dv.dot(dv);
    if (std::abs(normal.determinant()) < 1e-12) break;
    const Eigen::Vector2d step = normal.inverse() * Eigen::Vector2d(du.dot(r), dv.dot(r));
    u = std::clamp(u + step.x(), 0.0, 1.0), v = std::clamp(v + step.y(), 0.0, 1.0);
    if (step.norm() < 1e-7) break;
  }
  return {start.patch, u, v, evaluatePatch(lips_, lips_.control.data(), start.patch, u, v)};
}

PatchPoint PatchProjector::closest(const Eigen::Vector3d& point, const Eigen::Vector3d& normal, int side) const {
  const Sample* best = nullptr;
  double best_score = 1e300;
  for (const Sample& s : samples_) {
    const bool upper = s.patch == kUpperRight || s.patch == kUpperLeft;
    if ((side > 0 && !upper) || (side < 0 && upper)) continue;
    double d = (s.position - point).norm();
    if (s.normal.dot(normal) < 0) d += kWrongSidePenalty_mm;
    if (d < best_score) best_score = d, best = &s;
  }
  return refine(*best, point);
}

std::vector<BoundVertex> bindLips(const LipPatches& lips, const TriangleMesh& mesh, const std::vector<int>& side,
                                  const LipBindingOptions& options) {
  const PatchProjector projector(lips);
  Eigen::Vector3d lo = lips.control.front(), hi = lo;
  for (const auto& c : lips.control) lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
  lo.array() -= options.far_mm, hi.array() += options.far_mm;
  std::vector<BoundVertex> out;
  for (unsigned i = 0; i < mesh.positions.size(); ++i) {
    const Eigen::Vector3d x(mesh.positions[i].x, mesh.positions[i].y, mesh.positions[i].z);
    if ((x.array() < lo.array()).any() || (x.array() > hi.array()).any()) continue;
    const glm::vec3& n = mesh.normals[i];
    const PatchPoint on = projector.closest(x, Eigen::Vector3d(n.x, n.y, n.z), side.empty() ? 0 : side[i]);
    const Eigen::Vector3d offset = x - on.position;
    const double share = 1 - smoothstep(options.near_mm, options.far_mm, offset.norm());
    if (share > 0) out.push_back({i, on.patch, on.u, on.v, offset, share});
  }
  return out;
}

Eigen::Vector3d boundPosition(const LipPatches& lips, const std::vector<Eigen::Vector3d>& control,
                              const BoundVertex& bound) {
  return evaluatePatch(lips, control.data(), bound.patch, bound.u, bound.v) + bound.offset;
}

}  // namespace phonoscope::face
