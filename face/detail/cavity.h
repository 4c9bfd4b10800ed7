// Internal to the face library (face/detail/). The mouth cavity (SPEC 2.6): a dark bag
// behind the lips, from their inner lines back past the teeth to the throat. Its front
// ring lies on the inner lip lines (upper and lower halves meet there at rest, so the
// closed mouth is sealed); its lower half turns with the jaw, so it shows as a dark
// opening, with the teeth inside, when the mouth opens.
#pragma once

#include "face/detail/deformer.h"
#include "face/detail/skin.h"
#include "face/detail/stitch.h"
#include "face/mesh.h"
#include "face/rig.h"

namespace phonoscope::face {

struct Cavity {
  TriangleMesh mesh;    // material Cavity, rest positions
  LipSeam mouth;        // the front ring; the band is the ring behind it
  // Per vertex: the lips' weights at the front ring, blending back into the bag's own (jaw
  // 0 upper, 1 lower); the muscles' share 1 at the front (it moves like the lips) .. 0.
  RigWeights weights;
};

// The bag for `rig`'s rest lips with its front ring at m samples per lip patch side.
Cavity buildCavity(const Rig& rig, int m);

// The cavity just behind the lips moves with the skin in front of it: its rings that follow
// the muscles take the jaw and protrusion weights of the nearest face skin seen from the
// front, fading to the bag's own where the muscles let go.
void followSkin(const Skin& skin, Cavity& cavity);

}  // namespace phonoscope::face
