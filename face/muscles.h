// Muscle fields of the face (thesis 4.3; SPEC 2.2-2.4). A muscle moves a rest point by a
// displacement that is linear in its tension up to the "never past V1" limit, so each
// (muscle, point) pair reduces to an Influence: a direction, a gain per unit tension and
// a limit. A pose then costs one multiply-add per influence, in any scalar type (double,
// or ceres::Jet for exact derivatives in the fit).
#pragma once

#include "face/rig.h"

#include <limits>

namespace phonoscope::face {

struct Influence {
  Vec3 direction = Vec3::Zero();  // unit (zero when the point is not moved)
  double gain = 0;                // mm per unit tension
  double limit = std::numeric_limits<double>::infinity();  // mm, the most it may move
};

// Linear muscle (4.3.1): angular factor A = cos((mu/Omega) pi/2) inside the zone; radial
// factor R = cos((1 - D/Rs) pi/2) before Rs, cos(((D - Rs)/(Rf - Rs)) pi/2) up to Rf;
// gain K A R^e c_max toward V1, never past V1.
Influence linearInfluence(const LinearMuscle& m, const Vec3& rest);

// Sphincter (4.3.2): rho = |(x/Lx, y/Ly)| in the mouth plane, F = 1 - rho inside the
// ellipse; displacement K F (C - P) projected on the mouth plane.
Influence sphincterInfluence(const SphincterMuscle& m, const Vec3& rest);

// Sheet (4.3.3): along the fibres toward V1, cos((Lt/Rf) pi/2) across and
// cos(((Vi - VL)/Vf) pi/2) beyond V2.
Influence sheetInfluence(const SheetMuscle& m, const Vec3& rest);

template <class T>
Eigen::Matrix<T, 3, 1> displacement(const Influence& f, const T& tension) {
  T amount = tension * f.gain;
  if (amount > T(f.limit)) amount = T(f.limit);
  return f.direction.cast<T>() * amount;
}

}  // namespace phonoscope::face
