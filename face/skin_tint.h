// Skin that is not one colour (issue 14; thesis 8.6.2: "Skin colour is not uniform over
// the face, therefore a procedural algorithm could imitate stubble on the chin ..., the
// subtle redness of the cheeks and lips, the darkening under the eye lids and slight
// paleness of the bridge of the nose and forehead"). A per-vertex multiplier of the skin's
// linear colour, computed once per face from its rest positions in the face frame (+x the
// face's left, +y up, +z out) and its landmarks; the renderer multiplies the skin's albedo
// by it (face/mesh.h: TriangleMesh::skin_tints).
//
// Each region k is a truncated Gaussian about a point c_k placed from the landmarks, over
// the frontal plane, with widths s_k (the upper lip and the lids are narrow up and down,
// the forehead wide):
//
//   r^2    = ((x - c_x) / s_x)^2 + ((y - c_y) / s_y)^2,
//   g_k    = max(0, (exp(-r^2 / 2) - exp(-9/2)) / (1 - exp(-9/2)))   (1 at c_k, 0 past 3 s),
//
// and acts on the front of the head only, where the skin faces a frontal camera: with
// z_e the eyes' centres' mean depth,
//
//   w(z)   = smoothstep(z_e - 35, z_e - 10, z)                        (mm),
//
// so the back of the head at the same x, y is untouched. A region tints by its amplitude
// a_k along a colour direction d_k (per channel, linear RGB); the mottling is value noise
// n(p) in [-1, 1] (lattice values hashed from the cell and the seed, blended with the
// smoothstep fade t^2 (3 - 2 t), after Perlin's "An image synthesizer", SIGGRAPH 1985) of
// cell size L, along d_m. The tint is the product
//
//   T(p)   = prod_k (1 + a_k g_k(p) w(z) d_k)  *  (1 + a_m n(p / L) d_m),
//
// each factor within 1 +- a (|d| <= 1 per channel). The regions, for the SPEC 10 adult
// (widths scaled across by the eyes' distance / 63 mm and up and down by nasion to chin /
// 111 mm; centres from the landmarks, so they follow a head of other proportions):
//
//   cheeks      (eye_x + 0.1 (eye_x - nasion_x), nose_base_y + 0.35 (eye_y - nose_base_y)), s (11, 10),
//               redder, d (1, -0.6, -0.6)
//   under lids  (eye_x, eye_y - 13 (scaled as the heights)), s (9, 4), darker, d (-1, -1, -0.85)
//   nose bridge (nasion_x, midway nasion to nose tip), s (5, 13), paler, d (0.6, 1, 1)
//   forehead    (nasion_x, nasion_y + 0.3 (nasion_y - chin_y)), s (30, 16), paler, as the bridge
//   stubble     upper lip (midway nose base to upper lip, s (14, 4)) and chin (midway chin
//               to menton, s (24, 9)), darker and a little blue-grey, d (-1, -1, -0.8)
//   mottling    d (1, 0.7, 0.7): faint blotches, a little redder where brighter
//
// The amplitudes are an assumption, chosen small (a few per cent of linear colour, as the
// thesis' "subtle" and "slight" ask); the thesis gives no numbers.
#pragma once

#include "face/rig.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace phonoscope::face {

struct SkinTintOptions {
  double cheek_red = 0.05;        // a of the cheeks' redness
  double under_lid_dark = 0.07;   // a of the darkening under the lower lids
  double pale = 0.04;             // a of the paleness of the nose bridge and the forehead
  double stubble = 0;             // 0 none (the default) .. 1: a of the stubble is 0.12 times this
  double mottle = 0.025;          // a_m of the mottling
  double mottle_cell_mm = 11;     // L, the mottling's cell size
  std::uint64_t noise_seed = 0;   // the mottling's lattice (an identity's seed)
};

// One region of the tint: the truncated Gaussian g_k above, its amplitude and colour
// direction.
struct SkinRegion {
  const char* name;
  double centre_x, centre_y;  // mm, face frame
  double sigma_x, sigma_y;    // mm
  double amplitude;           // a_k
  glm::dvec3 direction;       // d_k
};

// The regions placed on a head with these landmarks (rig names: eye_l, eye_r, nasion,
// nose_tip, nose_base, upper_lip, chin, menton); throws std::invalid_argument naming a
// missing one.
std::vector<SkinRegion> skinRegions(const std::map<std::string, Vec3>& landmarks, const SkinTintOptions& options);

// The landmarks skinRegions needs.
const std::vector<std::string>& skinTintLandmarks();

// g_k at (x, y): 1 at the centre, 0 from 3 sigma on.
double regionWeight(const SkinRegion& region, double x, double y);

// w(z) for eyes at mean depth eye_z.
double frontWeight(double z, double eye_z);

// n(q) in [-1, 1]: value noise at q (in cells), its lattice drawn from `seed`.
double valueNoise(const glm::dvec3& q, std::uint64_t seed);

// T(p) for each position (linear RGB multipliers).
std::vector<glm::vec3> skinTints(const std::vector<glm::vec3>& positions, const std::map<std::string, Vec3>& landmarks,
                                 const SkinTintOptions& options = {});

}  // namespace phonoscope::face
