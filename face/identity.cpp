// Identities drawn from seeds (face/identity.h).
#include "face/identity.h"

#include "face/detail/head_shape.h"

#include <glm/common.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <stdexcept>

namespace phonoscope::face {
namespace {

// A named colour, sRGB display values.
struct Swatch {
  const char* name;
  glm::vec3 srgb;
};

// Darkest first: deep skin tones draw from the first kDarkSwatches only.
constexpr std::array<Swatch, 6> kIrises{{{"dark brown", {0.20f, 0.12f, 0.07f}},
                                         {"brown", {0.36f, 0.22f, 0.12f}},
                                         {"hazel", {0.45f, 0.38f, 0.20f}},
                                         {"green", {0.33f, 0.45f, 0.30f}},
                                         {"grey", {0.48f, 0.52f, 0.55f}},
                                         {"blue", {0.30f, 0.45f, 0.62f}}}};
constexpr std::array<Swatch, 6> kHairs{{{"black", {0.06f, 0.05f, 0.05f}},
                                        {"dark brown", {0.17f, 0.11f, 0.07f}},
                                        {"brown", {0.30f, 0.21f, 0.15f}},
                                        {"auburn", {0.45f, 0.20f, 0.10f}},
                                        {"light brown", {0.48f, 0.35f, 0.23f}},
                                        {"blonde", {0.72f, 0.60f, 0.42f}}}};
constexpr int kDarkSwatches = 2;
constexpr double kDeepTone = 0.6;
constexpr double kShaven = 0.6;  // the share of faces drawn without stubble

// Skin tones at 0, 0.25 (the default skin), 0.5, 0.75 and 1.
constexpr std::array<glm::vec3, 5> kSkinTones{{{0.96f, 0.80f, 0.71f},
                                               {0.87f, 0.68f, 0.58f},
                                               {0.76f, 0.55f, 0.42f},
                                               {0.55f, 0.37f, 0.26f},
                                               {0.33f, 0.21f, 0.15f}}};

glm::dvec3 linear(const glm::vec3& srgb) { return {srgbToLinear(srgb.r), srgbToLinear(srgb.g), srgbToLinear(srgb.b)}; }
glm::vec3 display(const glm::dvec3& c) {
  return glm::vec3(float(linearToSrgb(c.r)), float(linearToSrgb(c.g)), float(linearToSrgb(c.b)));
}

// The tone at t in 0..1, interpolated between the neighbouring anchors in linear light.
glm::vec3 skinAt(double t) {
  const double x = std::clamp(t, 0.0, 1.0) * (kSkinTones.size() - 1);
  const int k = std::min(int(x), int(kSkinTones.size()) - 2);
  const double f = x - k;
  return display(linear(kSkinTones[k]) * (1 - f) + linear(kSkinTones[k + 1]) * f);
}

// The lips: the default lip-to-skin ratio in linear light applied to this skin.
glm::vec3 lipFor(const glm::vec3& skin) {
  const Palette table = materialPalette();
  const glm::dvec3 ratio =
      linear(table[int(Material::Lip)]) / linear(table[int(Material::Skin)]);
  return display(glm::min(linear(skin) * ratio, glm::dvec3(1.0)));
}

template <std::size_t N>
const Swatch& pick(const std::array<Swatch, N>& swatches, int count, std::mt19937_64& rng) {
  return swatches[std::min(count - 1, int(unitDraw(rng) * count))];
}

// Lip control points and lip landmarks scaled in y about the lip line (y = 0 in the
// default rig: the inner lip lines and the corners lie on it).
Rig thickenLips(Rig rig, double scale) {
  for (Vec3& p : rig.lips.control) p.y() *= scale;
  for (const char* name : {"upper_lip", "lower_lip"}) rig.landmarks.at(name).y() *= scale;
  return rig;
}

// The head's own lip landmarks moved the same way, about its corners' line.
std::map<std::string, Vec3> thickenedTarget(std::map<std::string, Vec3> target, double scale) {
  const double line = 0.5 * (target.at("mouth_corner_l").y() + target.at("mouth_corner_r").y());
  for (const char* name : {"upper_lip", "lower_lip"}) {
    double& y = target.at(name).y();
    y = line + scale * (y - line);
  }
  return target;
}

}  // namespace

double unitDraw(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }

Identity::Identity() {
  const Palette table = materialPalette();
  skin = table[int(Material::Skin)], lip = table[int(Material::Lip)];
  iris = table[int(Material::Iris)], hair = table[int(Material::Brow)];
}

Identity identityFromSeed(std::uint64_t seed) {
  if (seed > kMaxSeed) throw std::runtime_error("identity " + std::to_string(seed) + " is past the largest seed, " +
                                                std::to_string(kMaxSeed));
  Identity id;
  id.seed = seed;
  if (seed == 0) return id;
  std::mt19937_64 rng(seed);
  id.proportions.face_width = 0.90 + 0.20 * unitDraw(rng);
  id.proportions.face_length = 0.90 + 0.20 * unitDraw(rng);
  id.proportions.nose_size = 0.85 + 0.35 * unitDraw(rng);
  id.lip_thickness = 0.75 + 0.50 * unitDraw(rng);
  id.skin_tone = unitDraw(rng);
  id.skin = skinAt(id.skin_tone);
  id.lip = lipFor(id.skin);
  const bool deep = id.skin_tone > kDeepTone;
  const Swatch& iris = pick(kIrises, deep ? kDarkSwatches : int(kIrises.size()), rng);
  const Swatch& hair = pick(kHairs, deep ? kDarkSwatches : int(kHairs.size()), rng);
  id.iris = iris.srgb, id.iris_name = iris.name;
  id.hair = hair.srgb, id.hair_name = hair.name;
  const double u = unitDraw(rng);
  id.stubble = u < kShaven ? 0.0 : (u - kShaven) / (1 - kShaven);
  return id;
}

Rig identityRig(const Identity& identity) {
  if (identity.seed == 0) return defaultRig();
  const Rig lips = thickenLips(defaultRig(), identity.lip_thickness);
  return placeRig(lips, thickenedTarget(HeadShape(identity.proportions).landmarks(), identity.lip_thickness));
}

FaceModel identityFace(const Identity& identity) {
  if (identity.seed == 0) return defaultFace();
  HeadOptions options;
  options.proportions = identity.proportions;
  options.skin_tint.stubble = identity.stubble;
  options.skin_tint.noise_seed = identity.seed;
  const Rig rig = identityRig(identity);
  return {buildHead(options, rig), rig};
}

Palette identityPalette(const Identity& identity) {
  Palette palette = materialPalette();
  palette[int(Material::Skin)] = identity.skin;
  palette[int(Material::Lip)] = identity.lip;
  palette[int(Material::Iris)] = identity.iris;
  palette[int(Material::Brow)] = identity.hair;
  palette[int(Material::Hair)] = identity.hair;
  return palette;
}

nlohmann::json identityJson(const Identity& identity) {
  const auto rgb = [](const glm::vec3& c) {
    const auto r = [](float v) { return std::round(v * 1e4) / 1e4; };
    return nlohmann::json::array({r(c.r), r(c.g), r(c.b)});
  };
  const HeadProportions& p = identity.proportions;
  return {{"seed", identity.seed},          {"face_width", p.face_width},
          {"face_length", p.face_length},   {"nose_size", p.nose_size},
          {"lip_thickness", identity.lip_thickness}, {"skin_tone", identity.skin_tone},
          {"skin", rgb(identity.skin)},     {"lip", rgb(identity.lip)},
          {"iris", rgb(identity.iris)},     {"iris_name", identity.iris_name},
          {"hair", rgb(identity.hair)},     {"hair_name", identity.hair_name},
          {"stubble", identity.stubble}};
}

}  // namespace phonoscope::face
