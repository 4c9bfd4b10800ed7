// The skin's tint (face/skin_tint.h).
#include "face/skin_tint.h"

#include "face/detail/deformer.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phonoscope::face {
namespace {

// The SPEC 10 adult's spans the region widths are authored for (mm).
constexpr double kEyeSpan = 63, kNasionToChin = 111;
constexpr double kStubble = 0.12;  // the stubble's amplitude at stubble = 1

const Vec3& landmark(const std::map<std::string, Vec3>& landmarks, const char* name) {
  const auto it = landmarks.find(name);
  if (it == landmarks.end()) throw std::invalid_argument(std::string("skin tint: no landmark '") + name + "'");
  return it->second;
}

// SplitMix64's finaliser (Steele, Lea and Flood 2014): a well-mixed 64-bit hash.
std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// The lattice value of cell (i, j, k), uniform in [-1, 1).
double latticeValue(std::int64_t i, std::int64_t j, std::int64_t k, std::uint64_t seed) {
  std::uint64_t h = mix(seed + 0x9e3779b97f4a7c15ull);
  for (std::int64_t c : {i, j, k}) h = mix(h ^ std::uint64_t(c));
  return double(h >> 11) * 0x1.0p-52 - 1.0;
}

}  // namespace

const std::vector<std::string>& skinTintLandmarks() {
  static const std::vector<std::string> names = {"eye_l",     "eye_r",     "nasion", "nose_tip",
                                                 "nose_base", "upper_lip", "chin",   "menton"};
  return names;
}

std::vector<SkinRegion> skinRegions(const std::map<std::string, Vec3>& landmarks, const SkinTintOptions& o) {
  const Vec3 &eye_l = landmark(landmarks, "eye_l"), &eye_r = landmark(landmarks, "eye_r");
  const Vec3 &nasion = landmark(landmarks, "nasion"), &nose_tip = landmark(landmarks, "nose_tip");
  const Vec3 &nose_base = landmark(landmarks, "nose_base"), &upper_lip = landmark(landmarks, "upper_lip");
  const Vec3 &chin = landmark(landmarks, "chin"), &menton = landmark(landmarks, "menton");
  const double sx = std::abs(eye_l.x() - eye_r.x()) / kEyeSpan, sy = (nasion.y() - chin.y()) / kNasionToChin;
  const glm::dvec3 red(1, -0.6, -0.6), dark(-1, -1, -0.85), pale(0.6, 1, 1), stubble(-1, -1, -0.8);
  std::vector<SkinRegion> regions;
  for (const Vec3* eye : {&eye_l, &eye_r}) {
    const double cheek_y = nose_base.y() + 0.35 * (eye->y() - nose_base.y());
    const double cheek_x = eye->x() + 0.1 * (eye->x() - nasion.x());
    regions.push_back({"cheek", cheek_x, cheek_y, 11 * sx, 10 * sy, o.cheek_red, red});
    regions.push_back({"under lid", eye->x(), eye->y() - 13 * sy, 9 * sx, 4 * sy, o.under_lid_dark, dark});
  }
  regions.push_back({"nose bridge", nasion.x(), 0.5 * (nasion.y() + nose_tip.y()), 5 * sx, 13 * sy, o.pale, pale});
  regions.push_back({"forehead", nasion.x(), nasion.y() + 0.3 * (nasion.y() - chin.y()), 30 * sx, 16 * sy, o.pale, pale});
  if (o.stubble > 0) {
    const double a = kStubble * o.stubble;
    regions.push_back({"upper lip stubble", upper_lip.x(), 0.5 * (nose_base.y() + upper_lip.y()), 14 * sx, 4 * sy, a, stubble});
    regions.push_back({"chin stubble", chin.x(), 0.5 * (chin.y() + menton.y()), 24 * sx, 9 * sy, a, stubble});
  }
  return regions;
}

double regionWeight(const SkinRegion& region, double x, double y) {
  const double u = (x - region.centre_x) / region.sigma_x, v = (y - region.centre_y) / region.sigma_y;
  const double floor = std::exp(-4.5);
  return std::max(0.0, (std::exp(-0.5 * (u * u + v * v)) - floor) / (1 - floor));
}

double frontWeight(double z, double eye_z) { return smoothstep(eye_z - 35, eye_z - 10, z); }

double valueNoise(const glm::dvec3& q, std::uint64_t seed) {
  const glm::dvec3 cell = glm::floor(q), t = q - cell;
  const glm::dvec3 f = glm::smoothstep(glm::dvec3(0.0), glm::dvec3(1.0), t);
  const auto i = std::int64_t(cell.x), j = std::int64_t(cell.y), k = std::int64_t(cell.z);
  double sum = 0;
  for (int c = 0; c < 8; ++c) {
    const int dx = c & 1, dy = (c >> 1) & 1, dz = c >> 2;
    const double w = (dx ? f.x : 1 - f.x) * (dy ? f.y : 1 - f.y) * (dz ? f.z : 1 - f.z);
    sum += w * latticeValue(i + dx, j + dy, k + dz, seed);
  }
  return sum;
}

std::vector<glm::vec3> skinTints(const std::vector<glm::vec3>& positions, const std::map<std::string, Vec3>& landmarks,
                                 const SkinTintOptions& options) {
  const std::vector<SkinRegion> regions = skinRegions(landmarks, options);
  const double eye_z = 0.5 * (landmark(landmarks, "eye_l").z() + landmark(landmarks, "eye_r").z());
  const glm::dvec3 mottle_direction(1, 0.7, 0.7);
  std::vector<glm::vec3> tints;
  tints.reserve(positions.size());
  for (const glm::vec3& p : positions) {
    const double front = frontWeight(p.z, eye_z);
    glm::dvec3 tint(1.0);
    if (front > 0)
      for (const SkinRegion& r : regions) tint *= 1.0 + r.amplitude * regionWeight(r, p.x, p.y) * front * r.direction;
    if (options.mottle > 0)
      tint *= 1.0 + options.mottle * valueNoise(glm::dvec3(p) / options.mottle_cell_mm, options.noise_seed) * mottle_direction;
    tints.push_back(glm::vec3(tint));
  }
  return tints;
}

}  // namespace phonoscope::face
