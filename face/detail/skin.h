// Internal to the face library (face/detail/). The procedural head's skin (SPEC 2.7, 10):
// the sculpted shape of face/detail/head_shape.h sampled on a latitude-longitude grid
// about a point inside the head, with three slits in the grid opened into the mouth hole
// and the two almond eye openings. The mouth hole's ring lies on the rig's lip outer
// boundary at rest, so the lips stitch into it; near the ring the skin's jaw and
// protrusion weights blend into the lips' own (a harmonic fill), so skin and lips move
// together.
#pragma once

#include "face/detail/deformer.h"
#include "face/detail/stitch.h"
#include "face/eyes.h"
#include "face/mesh.h"
#include "face/rig.h"

#include <array>

namespace phonoscope::face {

class HeadShape;
struct HeadOptions;

struct Skin {
  TriangleMesh mesh;                       // rest positions, material Skin
  LipSeam mouth;                           // the mouth hole's ring on the lips' outer boundary
  std::array<EyeOpening, 2> eye_openings;  // left (+x), right
  // Per vertex: the lips' weights at the ring; the muscles act on the face, fading out
  // from the jaw joints back, where the jaw alone moves the skin.
  RigWeights weights;
};

// The skin of `shape` with its mouth ring on `rig`'s rest lips. Throws on options out of
// range (ring samples 3..32, steps 0.5..20 degrees).
Skin buildSkin(const HeadShape& shape, const HeadOptions& options, const Rig& rig);

}  // namespace phonoscope::face
