// The default rig: SPEC 10's adult proportions, mouth centre at the origin, the mouth
// corners at x = +-25 (rest width 50 mm).
#include "face/rig.h"

#include <cmath>

namespace phonoscope::face {

namespace {

// Lip cross-sections at the centre, rows v = 0..3 as (y, z): the outer boundary, two
// vermilion control rows bulging forward, the inner lip line where the lips meet.
constexpr double kUpperRows[4][2] = {{8.0, 0.0}, {7.0, 4.5}, {1.8, 4.8}, {0.0, 2.0}};
constexpr double kLowerRows[4][2] = {{-10.0, -1.0}, {-9.5, 4.5}, {-2.0, 5.2}, {0.0, 2.0}};
// Control columns u = 0..3 from the centre to the corner: x, the cross-section's scale
// (zero at the corner: the lips meet in a point) and how far the column sits back.
constexpr double kColumnX[4] = {0.0, 9.0, 18.0, 25.0};
constexpr double kColumnScale[4] = {1.0, 1.0, 0.75, 0.0};
constexpr double kColumnBack[4] = {0.0, 0.0, -2.5, -7.0};
// Jaw weights per column (thesis 6.2.2: the corners turn by half the jaw angle).
constexpr double kLowerJaw[4] = {1.0, 1.0, 0.8, 0.5};
constexpr double kUpperJaw[4] = {0.0, 0.0, 0.15, 0.5};

void buildLips(Rig& rig) {
  LipPatches& lips = rig.lips;
  auto add = [&](Vec3 p, double jaw, double protrusion) {
    lips.control.push_back(p);
    rig.lip_jaw_weight.push_back(jaw);
    rig.lip_protrusion_weight.push_back(protrusion);
    return static_cast<int>(lips.control.size()) - 1;
  };
  auto protrusionOf = [](int i) { return std::pow(std::cos(M_PI / 2 * kColumnX[i] / 25.0), 2); };
  rig.corner_l = add({kColumnX[3], 0, kColumnBack[3]}, 0.5, 0);
  rig.corner_r = add({-kColumnX[3], 0, kColumnBack[3]}, 0.5, 0);
  for (int lower = 0; lower < 2; ++lower) {
    const auto& rows = lower ? kLowerRows : kUpperRows;
    const double* jaw = lower ? kLowerJaw : kUpperJaw;
    int centre[4];
    for (int j = 0; j < 4; ++j)
      centre[j] = add({0, rows[j][0], rows[j][1]}, jaw[0], protrusionOf(0));
    for (int side = 0; side < 2; ++side) {  // 0 right (-x), 1 left (+x)
      int patch = (lower ? 2 : 0) + side;
      double sx = side ? 1 : -1;
      for (int j = 0; j < 4; ++j) {
        lips.patches[patch][j * 4 + 0] = centre[j];
        for (int i = 1; i < 3; ++i) {
          Vec3 p{sx * kColumnX[i], kColumnScale[i] * rows[j][0],
                 kColumnBack[i] + kColumnScale[i] * rows[j][1]};
          lips.patches[patch][j * 4 + i] = add(p, jaw[i], protrusionOf(i));
        }
        lips.patches[patch][j * 4 + 3] = side ? rig.corner_l : rig.corner_r;
      }
    }
  }
}

// A left-side muscle and its mirror image on the right.
void addPair(Rig& rig, LinearMuscle m) {
  std::string base = m.name;
  m.name = base + "_l";
  m.parameter = base + "_l";
  rig.linear.push_back(m);
  m.name = base + "_r";
  m.parameter = base + "_r";
  m.attachment.x() = -m.attachment.x();
  m.insertion.x() = -m.insertion.x();
  rig.linear.push_back(m);
}

LinearMuscle linear(const char* name, Vec3 v1, Vec3 v2, double zone, double rsBefore,
                    double rfBeyond, double cmax, double elasticity = 1) {
  LinearMuscle m;
  m.name = name;
  m.attachment = v1;
  m.insertion = v2;
  m.zone_deg = zone;
  double length = (v2 - v1).norm();
  m.fall_start = length - rsBefore;
  m.fall_finish = length + rfBeyond;
  m.max_contraction = cmax;
  m.elasticity = elasticity;
  return m;
}

void buildMuscles(Rig& rig) {
  const Vec3 corner{25, 0, -7};
  // SPEC 10 attachments relative to the lip corner.
  addPair(rig, linear("zygomatic_major", corner + Vec3{25.8, 36.9, -20}, corner, 35, 2, 14, 13));
  addPair(rig, linear("risorius", corner + Vec3{37, 2, -23}, corner, 30, 2, 14, 10));
  addPair(rig, linear("depressor_anguli", corner + Vec3{7, -25, -5}, corner, 35, 2, 12, 9));
  addPair(rig, linear("levator_labii", {20, 42, -6}, {11, 8, 1}, 25, 2, 9, 6));
  addPair(rig, linear("depressor_labii", {12, -36, -8}, {9, -9, 2}, 28, 2, 8, 5));
  addPair(rig, linear("corrugator", {7, 80, 2}, {27, 88, 3}, 30, 2, 8, 6));
  // The orbicularis oris group: the sphincter squeeze plus the incisivus slips, which run
  // from the alveolar bone beside the midline to the corners and draw them medially.
  LinearMuscle incisivus = linear("incisivus", {6, 0, -2}, corner, 60, 1, 13, 15, 2);
  incisivus.name = "incisivus_l";
  incisivus.parameter = "orbicularis_oris";
  rig.linear.push_back(incisivus);
  incisivus.name = "incisivus_r";
  incisivus.attachment.x() = -6;
  incisivus.insertion.x() = -25;
  rig.linear.push_back(incisivus);
  LinearMuscle mentalis = linear("mentalis", {0, -18, -8}, {0, -38, -2}, 35, 2, 6, 5);
  mentalis.parameter = "mentalis";
  rig.linear.push_back(mentalis);
  // /f v/: the lower lip drawn up and back until its inner edge meets the upper incisors
  // (the inferior marginal fibres of orbicularis oris, with mentalis' lift), as one pull
  // toward a point behind the upper teeth.
  LinearMuscle tuck = linear("lower_lip_tuck", {0, 2, -14}, {0, -5, 1}, 45, 2, 6, 8);
  tuck.parameter = "lower_lip_tuck";
  rig.linear.push_back(tuck);

  SphincterMuscle orbicularis;
  orbicularis.name = orbicularis.parameter = "orbicularis_oris";
  orbicularis.centre = {0, -1, 0};
  orbicularis.semi_x = 30;
  orbicularis.semi_y = 15;
  orbicularis.spring = 0.9;
  rig.sphincters.push_back(orbicularis);

  for (int side = 0; side < 2; ++side) {
    double sx = side ? -1 : 1;
    const char* suffix = side ? "_r" : "_l";
    auto sheet = [&](const std::string& name, double x) {
      SheetMuscle m;
      m.name = m.parameter = name + suffix;
      m.attachment = {sx * x, 135, -20};
      m.insertion = {sx * x, 88, 4};
      m.half_width = 14;
      m.end_extension = 12;
      m.max_contraction = 7;
      rig.sheets.push_back(m);
    };
    sheet("frontalis_inner", 14);
    sheet("frontalis_outer", 40);
  }
}

}  // namespace

Rig defaultRig() {
  Rig rig;
  buildLips(rig);
  buildMuscles(rig);
  rig.landmarks = {
      {"mouth_corner_l", {25, 0, -7}}, {"mouth_corner_r", {-25, 0, -7}},
      {"upper_lip", {0, 8, 0}},        {"lower_lip", {0, -10, -1}},
      {"chin", {0, -36, -2}},          {"menton", {0, -45, -12}},
      {"nose_tip", {0, 26, 22}},       {"nose_base", {0, 20, 0}},
      {"nasion", {0, 75, -4}},         {"eye_l", {31.5, 66, -12}},
      {"eye_r", {-31.5, 66, -12}},     {"jaw_joint_l", {55, 27, -85}},
      {"jaw_joint_r", {-55, 27, -85}},
  };
  return rig;
}

}  // namespace phonoscope::face
