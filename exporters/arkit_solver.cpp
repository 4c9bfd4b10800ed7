// ARKit weights solved from the muscle model's mouth (exporters/blendshapes.h).
#include "exporters/blendshapes.h"

#include "exporters/detail/bounded_least_squares.h"
#include "face/rig.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace phonoscope::exporters {
namespace {

using face::Vec3;

// Shapes made of one muscle each: ARKit name, parameter.
const std::vector<std::pair<const char*, const char*>> kMuscleShapes = {
    {"mouthPucker", "orbicularis_oris"},     {"mouthSmileLeft", "zygomatic_major_l"},
    {"mouthSmileRight", "zygomatic_major_r"}, {"mouthFrownLeft", "depressor_anguli_l"},
    {"mouthFrownRight", "depressor_anguli_r"}, {"mouthStretchLeft", "risorius_l"},
    {"mouthStretchRight", "risorius_r"},     {"mouthUpperUpLeft", "levator_labii_l"},
    {"mouthUpperUpRight", "levator_labii_r"}, {"mouthLowerDownLeft", "depressor_labii_l"},
    {"mouthLowerDownRight", "depressor_labii_r"}, {"mouthShrugLower", "mentalis"},
    {"mouthRollLower", "lower_lip_tuck"}};  // the lower lip drawn in over the teeth (f, v)

// Shapes outside the mouth that are a parameter of the face: ARKit name, parameters (mean).
const std::vector<std::pair<const char*, std::vector<const char*>>> kParameterShapes = {
    {"eyeBlinkLeft", {"blink"}},          {"eyeBlinkRight", {"blink"}},
    {"browDownLeft", {"corrugator_l"}},   {"browDownRight", {"corrugator_r"}},
    {"browInnerUp", {"frontalis_inner_l", "frontalis_inner_r"}},
    {"browOuterUpLeft", {"frontalis_outer_l"}}, {"browOuterUpRight", {"frontalis_outer_r"}},
    {"noseSneerLeft", {"levator_labii_l"}}, {"noseSneerRight", {"levator_labii_r"}}};

constexpr double kRollShare = 0.7, kRollBack_mm = 2.0;
constexpr double kWeightCost_mm2 = 20;  // squared error a unit of weight must take off

int slotOf(const std::string& name) {
  const std::vector<std::string>& names = arkitNames();
  return int(std::find(names.begin(), names.end(), name) - names.begin());
}

std::vector<Vec3> difference(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  std::vector<Vec3> d(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) d[k] = a[k] - b[k];
  return d;
}

// The height of the inner lip line through `inner` (points ordered by x) at x, at rest.
double innerLineAt(std::vector<Vec3> inner, double x) {
  std::sort(inner.begin(), inner.end(), [](const Vec3& a, const Vec3& b) { return a.x() < b.x(); });
  for (std::size_t k = 0; k + 1 < inner.size(); ++k)
    if (x <= inner[k + 1].x()) {
      const double t = std::clamp((x - inner[k].x()) / (inner[k + 1].x() - inner[k].x()), 0.0, 1.0);
      return inner[k].y() + t * (inner[k + 1].y() - inner[k].y());
    }
  return inner.back().y();
}

// mouthRollLower / mouthRollUpper on the rest points: the outer points `outer` (indices of
// mouthPointNames()) 70 % of the way to the inner line through `inner`, and 2 mm back.
std::vector<Vec3> rolled(const std::vector<Vec3>& rest, const std::vector<int>& outer, const std::vector<int>& inner) {
  std::vector<Vec3> line, d(rest.size(), Vec3::Zero());
  for (int i : inner) line.push_back(rest[i]);
  for (int k : outer) d[k] = Vec3(0, kRollShare * (innerLineAt(line, rest[k].x()) - rest[k].y()), -kRollBack_mm);
  return d;
}

}  // namespace

const std::vector<std::string>& arkitNames() {
  static const std::vector<std::string> names = {
      "eyeBlinkLeft", "eyeLookDownLeft", "eyeLookInLeft", "eyeLookOutLeft", "eyeLookUpLeft", "eyeSquintLeft",
      "eyeWideLeft", "eyeBlinkRight", "eyeLookDownRight", "eyeLookInRight", "eyeLookOutRight", "eyeLookUpRight",
      "eyeSquintRight", "eyeWideRight", "jawForward", "jawRight", "jawLeft", "jawOpen", "mouthClose",
      "mouthFunnel", "mouthPucker", "mouthRight", "mouthLeft", "mouthSmileLeft", "mouthSmileRight",
      "mouthFrownLeft", "mouthFrownRight", "mouthDimpleLeft", "mouthDimpleRight", "mouthStretchLeft",
      "mouthStretchRight", "mouthRollLower", "mouthRollUpper", "mouthShrugLower", "mouthShrugUpper",
      "mouthPressLeft", "mouthPressRight", "mouthLowerDownLeft", "mouthLowerDownRight", "mouthUpperUpLeft",
      "mouthUpperUpRight", "browDownLeft", "browDownRight", "browInnerUp", "browOuterUpLeft", "browOuterUpRight",
      "cheekPuff", "cheekSquintLeft", "cheekSquintRight", "noseSneerLeft", "noseSneerRight", "tongueOut"};
  return names;
}

const std::vector<std::string>& ArkitSolver::mouthPointNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (int k = 0; k < 12; ++k) n.push_back("outer_" + std::to_string(k));
    for (int k = 0; k < 8; ++k) n.push_back("inner_" + std::to_string(k));
    n.push_back("jaw");
    return n;
  }();
  return names;
}

ArkitSolver::ArkitSolver(const face::MouthModel& model) : model_(model) {
  for (const std::string& name : mouthPointNames()) points_.push_back(model.pointIndex(name));
  rest_ = mouthPoints({});
  const std::vector<Vec3> jawOpen = mouthPoints({{"jaw", 1.0}});
  basis_.push_back({"jawOpen", difference(jawOpen, rest_), {{"jaw", 1.0}}, {}});
  // mouthClose: the lips of the open jaw moved to meet half way down the jaw's drop.
  const int lowerMid = int(std::find(mouthPointNames().begin(), mouthPointNames().end(), "inner_6") -
                           mouthPointNames().begin());
  const Vec3 halfDrop = 0.5 * (jawOpen[lowerMid] - rest_[lowerMid]);
  std::vector<Vec3> close(rest_.size(), Vec3::Zero());
  for (std::size_t k = 0; k + 1 < rest_.size(); ++k) close[k] = rest_[k] + halfDrop - jawOpen[k];
  basis_.push_back({"mouthClose", close, {}, {}});
  const face::Pose openJaw = {{"jaw", 0.3}};
  const face::Pose rounded = {{"jaw", 0.3}, {"orbicularis_oris", 1.0}};
  basis_.push_back({"mouthFunnel", difference(mouthPoints(rounded), mouthPoints(openJaw)), rounded, openJaw});
  const std::vector<std::string> parameters = model.parameterNames();
  for (const auto& [shape, parameter] : kMuscleShapes)
    if (std::find(parameters.begin(), parameters.end(), parameter) != parameters.end())
      basis_.push_back({shape, difference(mouthPoints({{parameter, 1.0}}), rest_), {{parameter, 1.0}}, {}});
  if (std::find(parameters.begin(), parameters.end(), "lower_lip_tuck") == parameters.end())  // a rig without it
    basis_.push_back({"mouthRollLower", rolled(rest_, {7, 8, 9, 10, 11}, {12, 19, 18, 17, 16}), {}, {}});
  basis_.push_back({"mouthRollUpper", rolled(rest_, {1, 2, 3, 4, 5}, {12, 13, 14, 15, 16}), {}, {}});

  displacements_.resize(3 * rest_.size(), basis_.size());
  for (std::size_t s = 0; s < basis_.size(); ++s) {
    slots_.push_back(slotOf(basis_[s].name));
    for (std::size_t k = 0; k < rest_.size(); ++k) displacements_.block<3, 1>(3 * k, s) = basis_[s].displacement_mm[k];
  }
  normal_ = displacements_.transpose() * displacements_;
  normal_.diagonal().array() += 1e-9 * normal_.diagonal().maxCoeff();  // unique where shapes are alike
}

Eigen::VectorXd ArkitSolver::refitted(const Eigen::VectorXd& chosen, const Eigen::VectorXd& c) const {
  Eigen::VectorXi used(chosen.size());
  int n = 0;
  for (int s = 0; s < int(chosen.size()); ++s)
    if (chosen[s] > 0) used[n++] = s;
  Eigen::MatrixXd G(n, n);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) {
    b[i] = c[used[i]];
    for (int j = 0; j < n; ++j) G(i, j) = normal_(used[i], used[j]);
  }
  const Eigen::VectorXd x = detail::boundedLeastSquares(G, b, 0.0, 1.0);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(chosen.size());
  for (int i = 0; i < n; ++i) w[used[i]] = x[i];
  return w;
}

std::vector<Vec3> ArkitSolver::mouthPoints(const face::Pose& pose) const {
  const std::vector<double> params = face::parameterVector(model_.rig(), pose);
  std::vector<Vec3> control(model_.controlCount()), all(model_.pointNames().size()), out;
  model_.evaluate(params.data(), control.data(), all.data());
  for (int i : points_) out.push_back(all[i]);
  return out;
}

ArkitFrame ArkitSolver::solve(const face::Pose& pose) const {
  const std::vector<Vec3> posed = mouthPoints(pose);
  Eigen::VectorXd d(3 * posed.size());
  for (std::size_t k = 0; k < posed.size(); ++k) d.segment<3>(3 * k) = posed[k] - rest_[k];
  // The shapes used: those of the fit with the cost, |Aw - d|^2 + cost sum(w) =
  // w'A'Aw - 2 (A'd - cost/2)'w + |d|^2. Their weights: the fit without it.
  const Eigen::VectorXd c = displacements_.transpose() * d;
  const Eigen::VectorXd chosen =
      detail::boundedLeastSquares(normal_, c - Eigen::VectorXd::Constant(c.size(), 0.5 * kWeightCost_mm2), 0.0, 1.0);
  const Eigen::VectorXd w = refitted(chosen, c);
  ArkitFrame frame;
  for (int s = 0; s < int(w.size()); ++s) frame.weights[slots_[s]] = w[s];
  frame.fit_rms_mm = std::sqrt((displacements_ * w - d).squaredNorm() / double(posed.size()));
  for (const auto& [shape, from] : kParameterShapes) {
    double sum = 0;
    for (const char* p : from) sum += pose.count(p) ? pose.at(p) : 0.0;
    frame.weights[slotOf(shape)] = sum / double(from.size());
  }
  return frame;
}

std::vector<Vec3> ArkitSolver::blend(const std::array<double, kArkitCount>& weights) const {
  std::vector<Vec3> points = rest_;
  for (std::size_t s = 0; s < basis_.size(); ++s)
    for (std::size_t k = 0; k < points.size(); ++k) points[k] += weights[slots_[s]] * basis_[s].displacement_mm[k];
  return points;
}

}  // namespace phonoscope::exporters
