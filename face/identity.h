// Many faces: the identity of a rendered person (head and face proportions, lip thickness,
// skin tone, eye and hair colour) drawn from a seed, so that clips for lip-reading data sets
// show many people while every clip stays reproducible from its seed.
//
// Seed 0 is the project's default face (SPEC 10's adult, the material table's colours),
// exactly. Any other seed s draws, from std::mt19937_64(s), in this order, each value as
// u = (next() >> 11) * 2^-53 (uniform in [0, 1), the same on every standard library):
//
//   face_width    = 0.90 + 0.20 u   scale of SPEC 10's widths (cheekbones 135 mm: 122..149)
//   face_length   = 0.90 + 0.20 u   scale of its heights (nasion to chin 120 mm: 108..132)
//   nose_size     = 0.85 + 0.35 u   scale of the nose (nasion to base 50 mm: 43..60)
//   lip_thickness = 0.75 + 0.50 u   scale of the lips' red heights (upper 8 mm: 6..10,
//                                   lower 10 mm: 7.5..12.5)
//   skin_tone     = u               0 lightest .. 1 deepest (below)
//   iris, hair    = one of the colours below, each equally likely; deep skin tones
//                   (skin_tone > 0.6) draw from the darker ones only
//   stubble       = 0 for u < 0.6, else (u - 0.6) / 0.4: six in ten faces shaven, the
//                   rest with stubble 0..1 (face/skin_tint.h: the chin and upper lip
//                   darkened by up to 12 %)
//
// The skin's tint (face/skin_tint.h) mottles with the seed's own noise.
//
// SPEC 10 gives the means; it cites no spread. The ranges are an assumption: about two
// standard deviations of adult faces either side, taking the standard deviation of a face's
// widths and heights as 5 % of the mean and of the lips' red heights as 12 % (the lips vary
// the most; nose size is widened to 0.85..1.2 because noses differ more than face outlines).
// All stay inside HeadProportions' 0.75..1.3.
//
// Skin tone runs through five authored sRGB tones, interpolated in linear light: light
// (0.96, 0.80, 0.71), the default skin (0.87, 0.68, 0.58) at 0.25, medium (0.76, 0.55, 0.42),
// brown (0.55, 0.37, 0.26) and deep (0.33, 0.21, 0.15). The lips keep the default's ratio of
// lip to skin in linear light (they darken with the skin). The hair on the scalp and the
// eyebrows take the hair colour (one hair style: the head's hairline).
#pragma once

#include "face/face_model.h"
#include "face/material.h"

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <random>
#include <string>

namespace phonoscope::face {

// The largest seed: 10^18 - 1, the largest whole number of 18 digits (what
// common::parseWhole reads); seeds are non-negative whole numbers.
inline constexpr std::uint64_t kMaxSeed = 999999999999999999ull;

struct Identity {
  Identity();  // seed 0: the default face, its colours the material table's

  std::uint64_t seed = 0;       // 0: the default face
  HeadProportions proportions;  // face_width, face_length, nose_size (ranges above)
  double lip_thickness = 1.0;   // scale of the lips' red heights about the lip line
  double skin_tone = 0.25;      // 0 lightest .. 1 deepest; 0.25 is the default skin
  double stubble = 0;           // 0 shaven (the default face) .. 1 (SkinTintOptions::stubble)
  glm::vec3 skin, lip, iris, hair;  // sRGB display values 0..1
  std::string iris_name = "blue", hair_name = "brown";
};

// Uniform in [0, 1) from the top 53 bits of the generator's next number: what every
// seeded draw of Phonoscope's looks uses (this file, render/variation.h), the same numbers
// on every standard library (std::uniform_real_distribution's are not).
double unitDraw(std::mt19937_64& rng);

// The identity of `seed` (0..kMaxSeed; throws std::runtime_error past it).
Identity identityFromSeed(std::uint64_t seed);

// The rig of an identity: the default rig with its lip control points and lip landmarks
// scaled in y about the lip line by lip_thickness, placed (placeRig) on the landmarks of a
// head of its proportions, the head's lip landmarks scaled alike. Identity 0: defaultRig().
Rig identityRig(const Identity& identity);

// The face of an identity: the head of its proportions built for identityRig (what makeFace
// does for proportions alone), its skin tinted with its stubble and its seed's mottling.
// Identity 0 is defaultFace().
FaceModel identityFace(const Identity& identity);

// The material table's colours with the identity's skin, lips, iris, and hair (scalp and brows).
Palette identityPalette(const Identity& identity);

// {"seed", "face_width", "face_length", "nose_size", "lip_thickness", "skin_tone", "skin",
//  "lip", "iris", "iris_name", "hair", "hair_name", "stubble"}, the colours as [r, g, b] sRGB.
nlohmann::json identityJson(const Identity& identity);

}  // namespace phonoscope::face
