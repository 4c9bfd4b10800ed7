// The mouth as the fit sees it: the rig evaluated on the lip control points only, and the
// named mouth points (SPEC 2.8) as fixed blends of them. Templated on the scalar so Ceres
// differentiates it exactly; cheap enough for thousands of evaluations per key.
#pragma once

#include "face/detail/deformer.h"
#include "face/pose.h"
#include "face/rig.h"

#include <memory>
#include <string>
#include <vector>

namespace phonoscope::face {

// Named points: outer_0..outer_11 and inner_0..inner_7 follow dlib's 68-point lip order
// (48-59, 60-67: outer_0 is the subject's right corner, the upper lip first); the aliases
// corner_l, corner_r, upper_outer_mid, lower_outer_mid, upper_inner_mid, lower_inner_mid;
// the Brooke & Summerfield lower-margin corners outer_lower_corner_{l,r},
// inner_lower_corner_{l,r}; and `jaw`, the chin point carried by the mandible (their
// point 1). These are the names of the traced-keys format (fitting/keys.h).
class MouthModel {
 public:
  explicit MouthModel(const Rig& rig);

  const Rig& rig() const { return rig_; }
  const std::vector<std::string>& parameterNames() const { return parameters_; }
  int parameterCount() const { return static_cast<int>(parameters_.size()); }
  const std::vector<std::string>& pointNames() const { return point_names_; }
  int pointIndex(const std::string& name) const;  // -1 when unknown
  int controlCount() const { return lips_.size(); }
  double restWidth() const { return rest_width_; }
  const std::vector<Vec3>& restPoints() const { return rest_points_; }  // pointNames() order

  // Posed lip control points (jaw, muscles, protrusion; controlCount() of them) and the
  // named points (pointNames() order) from tensions in parameterNames() order.
  template <class T>
  void evaluate(const T* params, Eigen::Matrix<T, 3, 1>* control, Eigen::Matrix<T, 3, 1>* points) const;

 private:
  Rig rig_;
  std::vector<std::string> parameters_, point_names_;
  Deformer lips_, skin_;  // skin_: skin points that are measured (the jaw extremity)
  std::vector<PatchBlend> blends_;  // per lip point
  double rest_width_;
  std::vector<Vec3> rest_points_;
};

template <class T>
void MouthModel::evaluate(const T* params, Eigen::Matrix<T, 3, 1>* control,
                          Eigen::Matrix<T, 3, 1>* points) const {
  lips_.deform(params, control);
  lips_.protrude(protrusionAmount(rig_.protrusion, rest_width_, mouthWidth(rig_, control)), control);
  const size_t lipPoints = blends_.size();
  for (size_t k = 0; k < lipPoints; ++k) {
    points[k].setZero();
    for (const auto& [index, w] : blends_[k]) points[k] += control[index] * T(w);
  }
  skin_.deform(params, points + lipPoints);
}

}  // namespace phonoscope::face
