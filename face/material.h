// The face's materials and how each one looks, in one table for every consumer: the
// renderer (Blinn-Phong specular strength and shininess), the glTF exporter (PBR
// roughness, two-sidedness) and the PLY writer (the vertex colour that stands for the
// material). Colours are authored as sRGB display values; linearRgb decodes them with the
// sRGB transfer function of IEC 61966-2-1:
//
//   C_linear = C / 12.92                      for C <= 0.04045,
//   C_linear = ((C + 0.055) / 1.055)^2.4      otherwise.
#pragma once

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>

namespace phonoscope::face {

// One material per vertex: the renderer shades lips, skin, teeth, eyes and the mouth
// cavity differently from one vertex buffer. A triangle's colour blends its vertices'
// materials, so a row of LipLine vertices draws the dark line where the lips meet.
enum class Material : std::uint8_t { Skin, Lip, Teeth, Cavity, Sclera, Iris, Pupil, Brow, LipLine, Tongue, Hair, Gum, Cloth };
constexpr int kMaterialCount = 13;

// The materials of the face's outer surface (skin, lips, hair) that facial expressions move.
bool isFaceSurface(Material m);

struct MaterialLook {
  const char* name;
  glm::vec3 srgb;       // colour as authored, sRGB display values 0..1
  float specular;       // Blinn-Phong highlight strength (renderer)
  float shininess;      // Blinn-Phong exponent (renderer)
  float roughness;      // PBR roughness (glTF)
  bool two_sided;       // seen from within or from both sides (cavity, gum): no culling; the
                        // closed parts (teeth, tongue) are seen from outside only
  bool in_mouth;        // inside the mouth: the renderer shades it darker the deeper it lies
  std::array<std::uint8_t, 3> ply_colour;  // the vertex colour standing for it in PLY files
};

const MaterialLook& materialLook(Material m);
const char* materialName(Material m);  // materialLook(m).name: "skin", "lip", ...

// The material's colour in linear light (the sRGB decoding above), for formats that store
// linear colour such as glTF's baseColorFactor.
glm::dvec3 linearRgb(Material m);

// The colours of every material, sRGB display values indexed by Material: the table's own
// (materialPalette) or tinted for another person (face/identity.h). The renderer draws
// with one (render::RenderOptions::palette); the rest of a look stays the table's.
using Palette = std::array<glm::vec3, kMaterialCount>;
Palette materialPalette();

// The sRGB transfer function of IEC 61966-2-1 (above) and its inverse, per component.
double srgbToLinear(double c);
double linearToSrgb(double c);

}  // namespace phonoscope::face
