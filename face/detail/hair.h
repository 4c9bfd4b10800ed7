// Internal to the face library (face/detail/). The hair: a closed shell of material Hair
// over the scalp (the skin's Hair vertices, above the hairline, face/detail/skin.cpp), so
// the skull reads as a head with hair. Its outer surface stands off the skin along the
// skin's normal by
//
//   h = 1 + (T - 1) smoothstep(0, 20, d),   T = 6 mm,
//
// d the height (mm) of the skin point above the hairline's rim, so the hair starts thin at
// the hairline (forehead, temples, over the ears, the nape) and is full 2 cm behind it; its
// inner surface lies 0.3 mm under the skin and a rim joins the two at the hairline. Every
// vertex is anchored on the skin (face/detail/skin_layer.h), so the hair moves with the
// scalp.
#pragma once

#include "face/detail/skin_layer.h"
#include "face/mesh.h"

namespace phonoscope::face {

// The hair over `skin` (rest positions, normals and materials). Throws when the skin has
// no hair.
SkinLayer buildHair(const TriangleMesh& skin);

}  // namespace phonoscope::face
