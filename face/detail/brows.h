// Internal to the face library (face/detail/). The eyebrows (SPEC 2.7): a thin closed band
// of material Brow laid on the skin above each eye, thick at the inner end and tapering
// outward, its top 0.2-0.5 mm proud of the skin so it shows with a clean outline; anchored
// to the skin (face/detail/skin_layer.h), it moves with the skin the muscles under it move
// (frontalis, corrugator).
#pragma once

#include "face/detail/skin_layer.h"
#include "face/eyes.h"
#include "face/mesh.h"

namespace phonoscope::face {

// Brows on `skin` (rest positions) above the eyes.
SkinLayer buildBrows(const TriangleMesh& skin, const Eyes& eyes);

}  // namespace phonoscope::face
