// Internal to the face library (face/detail/). The teeth (SPEC 2.5, 2.6): an upper and a
// lower dental arch behind the lips, each tooth a small rounded block on a horseshoe curve
// (incisors, canine, premolars, molars), held by a gum (gingiva) arch over their roots: a
// strip from the labial margin, scalloped (highest over a crown's middle, its papillae
// reaching down between crowns), over the crest to the lingual margin. The upper incisors'
// edges sit 3 mm below the lip line behind the upper lip (the 2-3 mm an adult's show with
// the lips apart), the lower incisors' and canines' 0.5 mm above the lip line, 5 mm behind
// the upper's front (a 3.5 mm overbite), so they show as the jaw opens (the lower lip's
// inner edge turns with the jaw as they do); the lower teeth behind stay below the upper.
// The upper arch and its gum are fixed to the skull, the lower turn with the jaw.
#pragma once

#include "face/mesh.h"
#include "face/rig.h"

namespace phonoscope::face {

struct Teeth {
  TriangleMesh upper, lower;  // material Teeth, each tooth a closed surface; the gum's strip Gum
};

// Arches placed from the rig's rest lips: the inner lip line's centre and the corners
// (the arch's width scales with the mouth's).
Teeth buildTeeth(const Rig& rig);

}  // namespace phonoscope::face
