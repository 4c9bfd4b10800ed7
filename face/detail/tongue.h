// Internal to the face library (face/detail/). The tongue (SPEC 2.6's mouth interior; the
// tongue shapes of lip-reading: Rhubarb's H, /l t d n/, /th/): a flattened ovoid on the
// floor of the mouth behind the lower incisors, carried by the jaw. Two parameters move
// its front: `tongue_tip_up` raises the tip to the alveolar ridge behind the upper
// incisors (/l t d n/), `tongue_out` pushes it forward between the incisal edges (/th/).
// Each is a target shape; a pose blends them linearly,
//
//   p = p_rest + tip_up (p_up - p_rest) + out' (p_out - p_rest),
//   out' = out min(1, jaw / kTongueOutJaw),
//
// the tongue coming out only as far as the jaw parts the incisors (and the lips with them):
// with the jaw closed it stays behind the teeth, whatever tongue_out says, so that a /th/
// blended into a closure never pushes it through the closed lips;
// the displacement of a point growing as w^2 with w its share of the length toward the
// tip (0 behind the middle, 1 at the tip), then the jaw turns the whole.
#pragma once

#include "face/mesh.h"
#include "face/rig.h"

namespace phonoscope::face {

// The jaw opening at which tongue_out reaches its full target: 5 degrees (Jaw::max_deg, 25 per
// unit), the incisal edges, which overlap by 3.5 mm closed (face/detail/teeth.h), about 2.5 mm
// apart (the /th/ preset opens the jaw as far).
inline constexpr double kTongueOutJaw = 0.2;

struct Tongue {
  TriangleMesh rest, tip_up, out;  // material Tongue; the same topology, the target shapes
};

// The tongue for `rig`'s rest lips, its tip behind the lower incisors (face/detail/teeth.h).
Tongue buildTongue(const Rig& rig);

}  // namespace phonoscope::face
