// Mouth measurements (SPEC 2.8): the named 3D mouth points of a pose, the width W (corner
// to corner), inner opening height H, outer height, inner-opening area and protrusion; and
// cameras that project points to 2D images, frontal or lateral, orthographic or pinhole.
#pragma once

#include "face/mouth_model.h"

#include <Eigen/Core>

#include <map>
#include <string>

namespace phonoscope::face {

struct MouthMeasures {
  double width_mm = 0;         // corner_l to corner_r
  double height_mm = 0;        // inner opening: upper to lower inner-lip midpoint (>= 0)
  double outer_height_mm = 0;  // upper to lower outer-lip midpoint
  double area_mm2 = 0;         // frontal area enclosed by the inner lip lines
  double protrusion_mm = 0;    // forward motion of the outer-lip midpoints from rest
  std::map<std::string, Vec3> points;
};

MouthMeasures measureMouth(const MouthModel& model, const Pose& pose);

// Frontal: looking along -z at the face, image x to the face's left (+x), image y down.
// Lateral: looking at the face's left side along -x, image x toward the face's front (+z).
struct Camera {
  enum class View { Frontal, Lateral };
  View view = View::Frontal;
  double pixels_per_mm = 4;          // at the mouth's depth
  Eigen::Vector2d centre{180, 144};  // image position of the face frame's origin
  double distance_mm = 0;            // 0: orthographic; otherwise pinhole camera distance

  template <class T>
  Eigen::Matrix<T, 2, 1> project(const Eigen::Matrix<T, 3, 1>& p) const {
    T depth = view == View::Frontal ? p.z() : p.x();
    T across = view == View::Frontal ? p.x() : p.z();
    T scale = T(pixels_per_mm);
    if (distance_mm > 0) scale = scale * T(distance_mm) / (T(distance_mm) - depth);
    return {T(centre.x()) + across * scale, T(centre.y()) - p.y() * scale};
  }
};

}  // namespace phonoscope::face
