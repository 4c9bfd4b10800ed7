// The procedural head (SPEC 2.7, 10): skin with a mouth hole and two eye openings, the
// teeth, the tongue, the mouth cavity, the eyes, the brows, the hair and the shoulders, built from a sculpted shape for a rig
// and bound to it. The skin's mouth ring and the cavity's front ring lie on the rig's rest
// lip lines, so the posed lips (face/face_model.h) close both seams at any tessellation.
#pragma once

#include "face/detail/cavity.h"
#include "face/detail/skin.h"
#include "face/detail/skin_layer.h"
#include "face/detail/teeth.h"
#include "face/detail/tongue.h"
#include "face/eyes.h"
#include "face/mesh.h"
#include "face/rig.h"
#include "face/skin_tint.h"

#include <map>
#include <memory>
#include <string>

namespace phonoscope::face {

// Proportions of a head, as scales of the SPEC 10 adult (each 0.75..1.3).
struct HeadProportions {
  double face_width = 1.0;   // across: cheekbones 135, jaw angles 105, pupils 63, mouth 50
  double face_length = 1.0;  // up and down: nasion to chin 120, nose base to lip line 20
  double nose_size = 1.0;    // nose length, projection (tip 20 in front of the lips), alae 35
};

struct HeadOptions {
  // The mouth ring is the lip outer boundary sampled at m points per patch side (4(m-1)
  // vertices); the face's column spacing follows from it (corner to corner in 2(m-1) steps).
  int mouth_ring_samples = 8;
  double face_row_step_deg = 2.0;  // row spacing over the face, seen from inside the head
  double back_step_deg = 7.0;      // spacing toward the back of the head and the poles
  HeadProportions proportions;
  SkinTintOptions skin_tint;       // the skin's tint (its mesh's skin_tints), from the head's landmarks
};

struct HeadRigging;  // the parts bound to a rig (face/detail/rigging.h)

// The head without the lips; rest positions in the face frame.
struct Head {
  Skin skin;                              // with the mouth ring and the eye openings, and
                                          // its mesh's skin_tints (HeadOptions::skin_tint)
  Teeth teeth;                            // upper (fixed) and lower (with the jaw)
  Tongue tongue;                          // on the floor of the mouth (with the jaw)
  Cavity cavity;                          // its front ring on the inner lip lines
  Eyes eyes;                              // the eyeballs' centres and radius
  SkinLayer brows;                        // material Brow, anchored on the skin above the eyes
  SkinLayer hair;                         // material Hair, a shell anchored on the scalp
  TriangleMesh shoulders;                 // material Cloth, under the neck (still)
  std::map<std::string, Vec3> landmarks;  // the head's own, under the rig's names
  std::shared_ptr<const HeadRigging> rigging;  // for the rig it was built with (bindHead)
};

// The head for `options` with its parts placed for `rig` and bound to it. Throws on
// options out of range (see HeadOptions, HeadProportions).
Head buildHead(const HeadOptions& options, const Rig& rig);

// (Re)binds a head's parts to a rig: call after changing the rig a head was built with.
void bindHead(Head& head, const Rig& rig);

}  // namespace phonoscope::face
