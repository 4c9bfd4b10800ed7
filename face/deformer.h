// Evaluates the rig on a fixed set of rest points, in the order of SPEC 2.5: jaw rotation,
// then the muscle displacements (computed at rest, carried by the jaw for points below the
// jaw line), then protrusion. Each muscle's influence on each point is precomputed, so a
// pose is one pass over the nonzero influences, in any scalar type (double or ceres::Jet).
#pragma once

#include "face/muscles.h"
#include "face/rig.h"

#include <Eigen/Geometry>

#include <cmath>
#include <vector>

namespace phonoscope::face {

// The share of the jaw's rotation a skin point follows: 1 below the jaw line (joint to lip
// corner, continued along the lip line), 0 above, smooth across it; faded out below the
// chin (the neck) and behind the joints.
double jawWeight(const Rig& rig, const Vec3& rest);

// How much of the protrusion a skin point takes (a Gaussian about the lip centre).
double protrusionWeight(const Rig& rig, const Vec3& rest);

class Deformer {
 public:
  // One jaw and one protrusion weight per rest point.
  Deformer(const Rig& rig, std::vector<Vec3> rest, std::vector<double> jaw_weight,
           std::vector<double> protrusion_weight);

  int size() const { return static_cast<int>(rest_.size()); }
  const std::vector<Vec3>& rest() const { return rest_; }

  // Jaw and muscles. params: tensions in rig.parameters() order; out: size() points.
  template <class T>
  void deform(const T* params, Eigen::Matrix<T, 3, 1>* out) const;

  // Protrusion (5.9): moves point i forward (+z) by amount * its protrusion weight.
  template <class T>
  void protrude(const T& amount, Eigen::Matrix<T, 3, 1>* out) const {
    for (int i = 0; i < size(); ++i) out[i].z() += amount * T(protrusion_weight_[i]);
  }

 private:
  struct Entry {
    int point;
    int parameter;
    Influence influence;
  };
  std::vector<Vec3> rest_;
  std::vector<double> jaw_weight_, protrusion_weight_;
  std::vector<Entry> entries_;  // sorted by point
  Vec3 pivot_, axis_;
  double max_rad_;
};

// Jaw rotation about the joint axis (Rodrigues), then muscles carried with it.
template <class T>
void Deformer::deform(const T* params, Eigen::Matrix<T, 3, 1>* out) const {
  using V = Eigen::Matrix<T, 3, 1>;
  using std::cos;
  using std::sin;
  for (int i = 0; i < size(); ++i) out[i] = rest_[i].cast<T>();
  for (const Entry& e : entries_) out[e.point] += displacement(e.influence, params[e.parameter]);
  const T theta = params[0] * T(max_rad_);
  const V axis = axis_.cast<T>(), pivot = pivot_.cast<T>();
  for (int i = 0; i < size(); ++i) {
    if (jaw_weight_[i] == 0) continue;
    T angle = theta * T(jaw_weight_[i]);
    T c = cos(angle), s = sin(angle);
    V v = out[i] - pivot;
    out[i] = pivot + v * c + axis.cross(v) * s + axis * (axis.dot(v) * (T(1.0) - c));
  }
}

}  // namespace phonoscope::face
