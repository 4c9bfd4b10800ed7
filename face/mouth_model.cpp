#include "face/mouth_model.h"

#include <algorithm>

namespace phonoscope::face {

namespace {

struct PointDef {
  const char* name;
  int patch;
  double u, v;
};

// dlib's lip order: the outer contour from the subject's right corner over the upper lip
// to the left corner and back along the lower lip; then the inner contour likewise.
const PointDef kLipPoints[] = {
    {"outer_0", kUpperRight, 1, 0},    {"outer_1", kUpperRight, 2. / 3, 0},
    {"outer_2", kUpperRight, 1. / 3, 0}, {"outer_3", kUpperRight, 0, 0},
    {"outer_4", kUpperLeft, 1. / 3, 0},  {"outer_5", kUpperLeft, 2. / 3, 0},
    {"outer_6", kUpperLeft, 1, 0},       {"outer_7", kLowerLeft, 2. / 3, 0},
    {"outer_8", kLowerLeft, 1. / 3, 0},  {"outer_9", kLowerLeft, 0, 0},
    {"outer_10", kLowerRight, 1. / 3, 0}, {"outer_11", kLowerRight, 2. / 3, 0},
    {"inner_0", kUpperRight, 1, 1},      {"inner_1", kUpperRight, 0.5, 1},
    {"inner_2", kUpperRight, 0, 1},      {"inner_3", kUpperLeft, 0.5, 1},
    {"inner_4", kUpperLeft, 1, 1},       {"inner_5", kLowerLeft, 0.5, 1},
    {"inner_6", kLowerLeft, 0, 1},       {"inner_7", kLowerRight, 0.5, 1},
    {"corner_l", kUpperLeft, 1, 0},      {"corner_r", kUpperRight, 1, 0},
    {"upper_outer_mid", kUpperLeft, 0, 0}, {"lower_outer_mid", kLowerLeft, 0, 0},
    {"upper_inner_mid", kUpperLeft, 0, 1}, {"lower_inner_mid", kLowerLeft, 0, 1},
    // Brooke & Summerfield's lower-margin corners (thesis 5.5.2): the lips meet at the
    // corner, so they are the corner itself; their point 1, the jaw, is a skin point.
    {"outer_lower_corner_l", kLowerLeft, 1, 0}, {"outer_lower_corner_r", kLowerRight, 1, 0},
    {"inner_lower_corner_l", kLowerLeft, 1, 1}, {"inner_lower_corner_r", kLowerRight, 1, 1},
};

std::vector<Vec3> skinPoints(const Rig& rig) {
  auto it = rig.landmarks.find("chin");
  return {it != rig.landmarks.end() ? it->second : Vec3{0, -36, -2}};
}

std::vector<double> skinJaw(const Rig& rig) {
  std::vector<double> w;
  for (const Vec3& p : skinPoints(rig)) w.push_back(jawWeight(rig, p));
  return w;
}

}  // namespace

MouthModel::MouthModel(const Rig& rig)
    : rig_(rig),
      parameters_(rig.parameters()),
      lips_(rig, rig.lips.control, rig.lip_jaw_weight, rig.lip_protrusion_weight),
      skin_(rig, skinPoints(rig), skinJaw(rig), std::vector<double>(skinPoints(rig).size(), 0.0)),
      rest_width_(mouthWidth(rig, rig.lips.control.data())) {
  for (const PointDef& d : kLipPoints) {
    point_names_.push_back(d.name);
    blends_.push_back(patchBlend(rig.lips, d.patch, d.u, d.v));
  }
  point_names_.push_back("jaw");
  std::vector<double> rest(parameters_.size(), 0.0);
  std::vector<Vec3> control(controlCount());
  rest_points_.resize(point_names_.size());
  evaluate(rest.data(), control.data(), rest_points_.data());
}

int MouthModel::pointIndex(const std::string& name) const {
  auto it = std::find(point_names_.begin(), point_names_.end(), name);
  return it == point_names_.end() ? -1 : static_cast<int>(it - point_names_.begin());
}

}  // namespace phonoscope::face
