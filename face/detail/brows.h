// Internal to the face library (face/detail/). The eyebrows (SPEC 2.7): a thin closed band
// of material Brow laid on the skin above each eye, thick at the inner end and tapering
// outward, a little proud of the skin so it shows with a clean outline; it moves with the
// muscles under it (frontalis, corrugator).
#pragma once

#include "face/eyes.h"
#include "face/mesh.h"

namespace phonoscope::face {

// Brows on `skin` (rest positions) above the eyes.
TriangleMesh buildBrows(const TriangleMesh& skin, const Eyes& eyes);

}  // namespace phonoscope::face
