// Internal to the face library (face/detail/). The shoulders and upper chest under the
// neck, clothed (material Cloth), so the neck ends in a body and not in space: a closed
// ellipsoid of semi-axes 165 (across), 105 (up), 100 (front to back) mm about (0, -200,
// -95) in the canonical head (under the neck's axis), placed with the head's proportions.
// The neck sinks into its top (y -95 on the axis, -100 at the neck's sides, -112 before and
// behind it), so the seam reads as a crew collar; the shoulders slope down to -158 at
// x = +-150, as the trapezius does (SPEC 10 gives no torso: the sizes are assumptions of an
// adult's shoulder breadth ~330-400 and chest depth ~200-240). It stays still: the rig
// does not move it.
#pragma once

#include "face/detail/head_shape.h"
#include "face/mesh.h"

namespace phonoscope::face {

TriangleMesh buildShoulders(const HeadShape& shape);

}  // namespace phonoscope::face
