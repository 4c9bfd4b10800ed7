// Internal to the face library (face/detail/). Evaluates the rig on a fixed set of rest
// points in the order of SPEC 2.5: jaw rotation, then the muscle displacements (computed
// at rest, carried by the jaw for points below the jaw line), then protrusion. Each
// muscle's influence on each point is precomputed, so a pose is one pass over the
// nonzero influences, in any scalar type (double or ceres::Jet).
//
// The jaw turns a point p by theta = jaw * jaw_max times its jaw weight about the unit axis
// a through the joints (pivot c), by Rodrigues' formula:
//
//   p' = c + v cos(theta) + (a x v) sin(theta) + a (a . v)(1 - cos(theta)),   v = p - c.
#pragma once

#include "face/mesh.h"
#include "face/muscles.h"
#include "face/rig.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <vector>

namespace phonoscope::face {

// 0 at or below e0, 1 at or above e1, 3t^2 - 2t^3 between (t = (x - e0) / (e1 - e0));
// e0 > e1 gives the falling edge.
inline double smoothstep(double e0, double e1, double x) {
  double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

// The share of the jaw's rotation a skin point follows: 1 below the jaw line (joint to lip
// corner, continued along the lip line), 0 above, smooth across it; faded out below the
// chin (the neck) and behind the joints.
double jawWeight(const Rig& rig, const Vec3& rest);

// How much of the protrusion a skin point takes (a Gaussian about the lip centre).
double protrusionWeight(const Rig& rig, const Vec3& rest);

// The rig without muscles: the jaw alone.
Rig jawOnly(const Rig& rig);

// A mesh's positions as rest points.
std::vector<Vec3> restPositions(const TriangleMesh& mesh);

class Deformer {
 public:
  // One jaw and one protrusion weight per rest point.
  Deformer(const Rig& rig, std::vector<Vec3> rest, std::vector<double> jaw_weight,
           std::vector<double> protrusion_weight);

  int size() const { return static_cast<int>(rest_.size()); }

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

// Muscles at rest, then the jaw's turn (Rodrigues, above) carrying them.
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

// Per rest point of a part: the share of the jaw's rotation it follows, of the
// protrusion it takes, and of the muscles' displacement (1 where they act fully, 0 where
// the jaw alone moves it).
struct RigWeights {
  std::vector<double> jaw, protrusion, muscle_share;
};

// A part moved by the whole rig where the muscles act and by the jaw alone elsewhere:
// with share s, p = p_jaw + s (p_rig - p_jaw); then the protrusion. The whole rig is
// evaluated only on the points with s > 0.
class BlendedDeformer {
 public:
  BlendedDeformer(const Rig& rig, const std::vector<Vec3>& rest, const RigWeights& weights);

  int size() const { return jaw_.size(); }

  // The posed points (size() of them) for tensions in rig.parameters() order and the
  // protrusion amount.
  std::vector<Vec3> deform(const double* params, double protrusion) const;

 private:
  std::vector<unsigned> muscled_;  // the points with a share above 0
  std::vector<double> share_;
  Deformer rig_, jaw_;             // rig_: on muscled_ only
};

}  // namespace phonoscope::face
