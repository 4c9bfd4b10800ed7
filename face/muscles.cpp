#include "face/muscles.h"

#include <algorithm>
#include <cmath>

namespace phonoscope::face {

namespace {
constexpr double kHalfPi = M_PI / 2;
}

Influence linearInfluence(const LinearMuscle& m, const Vec3& rest) {
  Influence f;
  Vec3 toPoint = rest - m.attachment;
  double d = toPoint.norm();
  Vec3 axis = m.insertion - m.attachment;
  if (d <= 0 || d >= m.fall_finish || axis.norm() <= 0) return f;
  double cosMu = std::clamp(toPoint.dot(axis) / (d * axis.norm()), -1.0, 1.0);
  double mu = std::acos(cosMu) * 180 / M_PI;
  if (mu > m.zone_deg) return f;
  double angular = std::cos(mu / m.zone_deg * kHalfPi);
  double radial = d < m.fall_start
                      ? std::cos((1 - d / m.fall_start) * kHalfPi)
                      : std::cos((d - m.fall_start) / (m.fall_finish - m.fall_start) * kHalfPi);
  f.direction = -toPoint / d;
  f.gain = m.spring * angular * std::pow(std::max(radial, 0.0), m.elasticity) * m.max_contraction;
  f.limit = d;
  return f;
}

Influence sphincterInfluence(const SphincterMuscle& m, const Vec3& rest) {
  Influence f;
  Vec3 local = rest - m.centre;
  double x = local.dot(m.axis_x), y = local.dot(m.axis_y);
  double rho = std::hypot(x / m.semi_x, y / m.semi_y);
  Vec3 inPlane = x * m.axis_x + y * m.axis_y;
  double r = inPlane.norm();
  if (rho >= 1 || r <= 0) return f;
  f.direction = -inPlane / r;
  f.gain = m.spring * (1 - rho) * r;
  return f;
}

Influence sheetInfluence(const SheetMuscle& m, const Vec3& rest) {
  Influence f;
  Vec3 fibre = m.insertion - m.attachment;
  double length = fibre.norm();
  if (length <= 0) return f;
  fibre /= length;
  Vec3 local = rest - m.attachment;
  double along = local.dot(fibre);
  double across = (local - along * fibre).norm();
  if (along <= 0 || across >= m.half_width || along >= length + m.end_extension) return f;
  double acrossFactor = std::cos(across / m.half_width * kHalfPi);
  double alongFactor = along <= length ? 1.0 : std::cos((along - length) / m.end_extension * kHalfPi);
  f.direction = -fibre;
  f.gain = m.spring * acrossFactor * alongFactor * m.max_contraction;
  f.limit = along;
  return f;
}

}  // namespace phonoscope::face
