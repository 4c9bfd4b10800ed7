// Internal to the face library (face/detail/). The hair: a closed shell of material Hair
// over the scalp, so the skull reads as a head with hair.
//
// The hairline is a curve on the skin: the skin point p (face frame, mm) is scalp where
//
//   H(p) = L (y / L - h(z)) > 0,
//   h(z) = 128 - 48 smoothstep(-45, -105, z) - 50 smoothstep(-130, -175, z),
//
// L the face length's scale (HeadProportions::face_length): 128 mm up over the forehead
// (about 55 mm above the brows), falling behind the temples to 80 mm over the ears and
// 30 mm at the nape. The shell's edge lies on H = 0, found on the skin's edges, so it runs
// smoothly across the skin's grid rather than in its steps. Its outer surface stands off
// the skin along the skin's normal by
//
//   t = 1 + (T - 1) smoothstep(0, 20, d),   T = 6 mm,
//
// d the distance (mm) of the skin point from the hairline, so the hair starts thin at the
// hairline (forehead, temples, over the ears, the nape) and is full 2 cm behind it; its
// inner surface lies 0.3 mm under the skin and a rim joins the two at the hairline. Every
// vertex is anchored on the skin (face/detail/skin_layer.h), so the hair moves with the
// scalp.
#pragma once

#include "face/detail/skin_layer.h"
#include "face/mesh.h"

#include <glm/vec3.hpp>

namespace phonoscope::face {

// H(p) above: the height (mm) of the skin point `p` above the hairline of a face whose
// heights are scaled by `face_length`.
double heightAboveHairline(const glm::vec3& p, double face_length);

// The hair over `skin` (rest positions and normals), on its scalp: the triangles whose
// corners all have H > 0. Throws when the skin has no scalp.
SkinLayer buildHair(const TriangleMesh& skin, double face_length);

}  // namespace phonoscope::face
