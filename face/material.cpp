#include "face/material.h"

#include <cmath>

namespace phonoscope::face {

namespace {

// Skin; lip (redder, a little darker than the skin, as the vermilion is); teeth; cavity (a
// dark red, shaded darker with depth, so the opening reads); sclera; iris; pupil; brow; the
// lip line (the shadowed inner edge of the lips, where they meet: what a reader of lips,
// or a landmark model, takes for the mouth's opening); tongue; hair (the brows' colour: an
// identity draws one hair colour for both, face/identity.h); gum (the gingiva holding the
// teeth: pink-red, paler and less saturated than the lips, wet); cloth (the shirt on the
// shoulders, a matt dark blue-grey).
// The PLY colours are labels read back by readMesh, not the 8-bit rounding of srgb.
constexpr std::array<MaterialLook, kMaterialCount> kMaterialLooks{{
    {"skin", {0.87f, 0.68f, 0.58f}, 0.10f, 16.f, 0.65f, false, false, {224, 172, 150}},
    {"lip", {0.72f, 0.36f, 0.37f}, 0.25f, 32.f, 0.45f, false, false, {190, 90, 95}},
    {"teeth", {0.94f, 0.92f, 0.85f}, 0.35f, 48.f, 0.30f, false, true, {240, 236, 222}},
    {"cavity", {0.12f, 0.035f, 0.04f}, 0.00f, 1.f, 0.90f, true, true, {40, 12, 14}},
    {"sclera", {0.95f, 0.94f, 0.92f}, 0.50f, 64.f, 0.25f, false, false, {250, 250, 248}},
    {"iris", {0.30f, 0.45f, 0.62f}, 0.50f, 64.f, 0.25f, false, false, {70, 110, 150}},
    {"pupil", {0.03f, 0.03f, 0.04f}, 0.60f, 96.f, 0.20f, false, false, {10, 10, 12}},
    {"brow", {0.30f, 0.21f, 0.15f}, 0.03f, 8.f, 0.90f, false, false, {90, 60, 40}},
    {"lip_line", {0.28f, 0.085f, 0.095f}, 0.10f, 24.f, 0.50f, false, false, {80, 25, 28}},
    {"tongue", {0.74f, 0.38f, 0.40f}, 0.30f, 24.f, 0.45f, false, true, {185, 95, 100}},
    {"hair", {0.30f, 0.21f, 0.15f}, 0.08f, 12.f, 0.85f, false, false, {60, 40, 28}},
    {"gum", {0.80f, 0.52f, 0.52f}, 0.30f, 32.f, 0.40f, true, true, {215, 140, 140}},
    {"cloth", {0.24f, 0.27f, 0.33f}, 0.04f, 8.f, 0.95f, false, false, {62, 70, 86}},
}};

}  // namespace

double srgbToLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

double linearToSrgb(double c) { return c <= 0.0031308 ? c * 12.92 : 1.055 * std::pow(c, 1 / 2.4) - 0.055; }

Palette materialPalette() {
  Palette palette;
  for (int i = 0; i < kMaterialCount; ++i) palette[i] = kMaterialLooks[i].srgb;
  return palette;
}

const MaterialLook& materialLook(Material m) { return kMaterialLooks[static_cast<int>(m)]; }

bool isFaceSurface(Material m) {
  return m == Material::Skin || m == Material::Lip || m == Material::LipLine || m == Material::Hair;
}

const char* materialName(Material m) { return materialLook(m).name; }

glm::dvec3 linearRgb(Material m) {
  const glm::vec3& c = materialLook(m).srgb;
  return {srgbToLinear(c.r), srgbToLinear(c.g), srgbToLinear(c.b)};
}

}  // namespace phonoscope::face
