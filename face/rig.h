// The rig: everything that moves the face, as data (SPEC 2), so that any face topology can
// be rigged (the thesis' claim: the muscle process is independent of the topology). Read
// and written as JSON; lengths in millimetres in the face frame.
#pragma once

#include "face/lips.h"

#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

namespace phonoscope::face {

using Vec3 = Eigen::Vector3d;

// Thesis 4.3.1 (Waters 1987): pulls skin toward its bone attachment inside a cone.
struct LinearMuscle {
  std::string name;
  std::string parameter;         // pose name whose tension drives it
  Vec3 attachment{0, 0, 0};      // V1, on the bone
  Vec3 insertion{0, 0, 1};       // V2, in the skin
  double zone_deg = 40;          // Omega, half-angle of the zone of influence
  double fall_start = 10;        // Rs, mm from V1: where the radial factor peaks
  double fall_finish = 20;       // Rf, mm from V1: where it has fallen to zero
  double spring = 1;             // K, 0..1
  double elasticity = 1;         // e >= 1: the radial factor is raised to this power
  double max_contraction = 10;   // c_max, mm
};

// Thesis 4.3.2: the string-bag squeeze toward a centre inside an ellipse.
struct SphincterMuscle {
  std::string name;
  std::string parameter;
  Vec3 centre{0, 0, 0};
  Vec3 axis_x{1, 0, 0}, axis_y{0, 1, 0};  // unit axes of the mouth plane
  double semi_x = 30, semi_y = 15;        // Lx, Ly (mm)
  double spring = 1;                      // K
};

// Thesis 4.3.3: parallel fibres along V1->V2 (frontalis).
struct SheetMuscle {
  std::string name;
  std::string parameter;
  Vec3 attachment{0, 0, 0};   // V1, where the fibres pull toward
  Vec3 insertion{0, 0, 1};    // V2, the fibres' skin end
  double half_width = 10;     // Rf across the fibres
  double end_extension = 10;  // Vf beyond V2
  double spring = 1;
  double max_contraction = 8;
};

// Thesis 4.5.3, 6.2.2: the mandible rotates about the axis through both joints; points
// below the jaw line (joint to lip corner) follow it with a smooth weight.
struct Jaw {
  Vec3 joint_l{55, 27, -85}, joint_r{-55, 27, -85};  // temporomandibular joints
  double max_deg = 25;    // jaw = 1 rotates by this (anatomical limit ~40)
  double blend_mm = 8;    // width of the smooth weight across the jaw line
  double chin_y = -45;    // the jaw's lowest point: the weight fades out below it (neck)
};

// Protrusion (thesis 5.9 after Fromkin; SPEC 2.5): after the muscles and the jaw, the
// lips move forward (+z) by
//
//   kappa * max(0, W_rest - W),
//
// W the corner-to-corner mouth width, each point by that times its protrusion weight.
struct Protrusion {
  double gain = 0.22;                    // kappa, mm forward per mm of narrowing
  Vec3 centre{0, -1, 0};                 // lip centre
  double radius_x = 18, radius_y = 22;   // Gaussian reach of the weight on the skin
};

// The forward motion kappa * max(0, W_rest - W) for mouth width `width` (any scalar type:
// double or ceres::Jet).
template <class T>
T protrusionAmount(const Protrusion& protrusion, double rest_width, const T& width) {
  T narrowing = T(rest_width) - width;
  if (narrowing < T(0.0)) narrowing = T(0.0);
  return T(protrusion.gain) * narrowing;
}

struct Rig {
  std::vector<LinearMuscle> linear;
  std::vector<SphincterMuscle> sphincters;
  std::vector<SheetMuscle> sheets;
  Jaw jaw;
  Protrusion protrusion;
  LipPatches lips;
  std::vector<double> lip_jaw_weight;         // per lip control point: 0 upper .. 1 lower
  std::vector<double> lip_protrusion_weight;  // per lip control point
  int corner_l = -1, corner_r = -1;           // lip control indices of the mouth corners
  std::map<std::string, Vec3> landmarks;      // named points for placing the rig

  // "jaw", then every parameter the muscles name (first-use order), then "blink", "pupil",
  // "tongue_tip_up", "tongue_out".
  std::vector<std::string> parameters() const;
};

// The mouth width W (SPEC 2.8): corner to corner over lip control points (posed, or the
// rest ones: rig.lips.control).
template <class T>
T mouthWidth(const Rig& rig, const Eigen::Matrix<T, 3, 1>* control) {
  return (control[rig.corner_l] - control[rig.corner_r]).norm();
}

// The project's default rig (SPEC 10 proportions; mouth centre at the origin).
Rig defaultRig();

// Tensions in the order of rig.parameters(); throws naming the parameter when a name is
// unknown or a value is not a finite number in 0..1.
std::vector<double> parameterVector(const Rig& rig, const std::map<std::string, double>& pose);

Rig rigFromJson(const std::string& text, const std::string& source);  // source names the file
std::string rigToJson(const Rig& rig);
Rig readRig(const std::string& path);

// Places `rig` on another face: a thin-plate-spline warp that carries the rig's landmarks
// onto `target` (at least 5 shared names) moves every attachment, insertion, centre, joint
// and lip control point; lengths scale with the warp's mean scale.
Rig placeRig(const Rig& rig, const std::map<std::string, Vec3>& target);

}  // namespace phonoscope::face
