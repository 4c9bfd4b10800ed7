#include "face/measurements.h"

#include <algorithm>
#include <cmath>

namespace phonoscope::face {

namespace {

// Frontal (x, y) area between the inner lip lines, sampled along both halves.
double innerArea(const MouthModel& model, const std::vector<Vec3>& control) {
  const LipPatches& lips = model.rig().lips;
  constexpr int kSamples = 16;
  double area = 0;
  for (int side = 0; side < 2; ++side) {
    int upper = side ? kUpperLeft : kUpperRight, lower = side ? kLowerLeft : kLowerRight;
    for (int k = 0; k < kSamples; ++k) {
      double u0 = double(k) / kSamples, u1 = double(k + 1) / kSamples;
      Vec3 a0 = evaluatePatch<double>(lips, control.data(), upper, u0, 1);
      Vec3 a1 = evaluatePatch<double>(lips, control.data(), upper, u1, 1);
      Vec3 b0 = evaluatePatch<double>(lips, control.data(), lower, u0, 1);
      Vec3 b1 = evaluatePatch<double>(lips, control.data(), lower, u1, 1);
      double h0 = std::max(0.0, a0.y() - b0.y()), h1 = std::max(0.0, a1.y() - b1.y());
      double dx = std::abs(0.5 * (a1.x() + b1.x()) - 0.5 * (a0.x() + b0.x()));
      area += 0.5 * (h0 + h1) * dx;
    }
  }
  return area;
}

}  // namespace

MouthMeasures measureMouth(const MouthModel& model, const Pose& pose) {
  std::vector<double> params = parameterVector(model.rig(), pose);
  std::vector<Vec3> control(model.controlCount()), points(model.pointNames().size());
  model.evaluate(params.data(), control.data(), points.data());
  const std::vector<Vec3>& rest = model.restPoints();
  auto at = [&](const std::vector<Vec3>& v, const char* name) { return v[model.pointIndex(name)]; };
  MouthMeasures m;
  for (size_t k = 0; k < points.size(); ++k) m.points[model.pointNames()[k]] = points[k];
  m.width_mm = mouthWidth(model.rig(), control.data());
  m.height_mm = std::max(0.0, at(points, "upper_inner_mid").y() - at(points, "lower_inner_mid").y());
  m.outer_height_mm = at(points, "upper_outer_mid").y() - at(points, "lower_outer_mid").y();
  m.area_mm2 = innerArea(model, control);
  auto front = [&](const std::vector<Vec3>& v) {
    return 0.5 * (at(v, "upper_outer_mid").z() + at(v, "lower_outer_mid").z());
  };
  m.protrusion_mm = front(points) - front(rest);
  return m;
}

}  // namespace phonoscope::face
