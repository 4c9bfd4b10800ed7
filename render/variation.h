// Variation of a clip, drawn from a seed: the light's direction and colour, the camera's
// angle and distance, a small natural head motion and blinking, so that clips for
// lip-reading data sets differ in the ways real footage does while each stays
// reproducible from its seed. Seed 0 is no variation (the clip as without it, to the byte).
//
// A seed s > 0 draws from std::mt19937_64(s XOR 0x5bd1e9955bd1e995) (a stream apart from
// the identity of the same number, face/identity.h), each value u = face::unitDraw, in
// this order:
//
//   light azimuth    -25 + 50 u deg    the three lights turned together (render::Lighting)
//   light elevation  -15 + 30 u deg
//   light warmth     w = -1 + 2 u      tint = intensity * (1 + 0.06 w, 1, 1 - 0.10 w):
//   light intensity  0.9 + 0.2 u       warmer (tungsten-like) to cooler (daylight-like)
//   camera azimuth   -6 + 12 u deg     the view turned about its box's centre: front stays front
//   camera elevation -4 + 8 u deg
//   camera distance  0.94 + 0.14 u     times the view's 1 m (the face 0.93..1.06 as large)
//   head motion      per axis (yaw, pitch, roll, x, y, z): two sines,
//                      a * sin(2 pi f1 t + p1) + 0.35 a * sin(2 pi f2 t + p2),
//                      a = A (0.5 + 0.5 u), f1 = 0.15 + 0.2 u Hz, f2 = 0.5 + 0.4 u Hz,
//                      p1, p2 = 2 pi u; A = 2.5, 2, 1.2 deg and 2, 1.5, 2 mm
//   blinks           rate 14 + 6 u per minute, each 0.10 + 0.05 u s long; the gaps between
//                    blinks are the mean gap times 0.5 + u (a fresh u per gap)
//
// The head turns about a pivot at the top of the neck, (0, -70, -80) mm in the face frame
// (behind and below the jaw), rotations applied roll, then pitch, then yaw, then the
// translation. A blink closes the lids over its first third (a quarter sine) and opens them
// over the rest (SPEC 2.7's `blink` from 0 to 1 and back), on top of the tracks' own blink.
// Sources and assumptions: Bentivoglio et al. (1997, Movement Disorders 12) measured a
// mean of 17 blinks a minute at rest (26 in conversation, 4.5 reading); the range 14..20 is
// around the rest figure, as an actor reading lines is between the two. The durations
// (100-150 ms), the faster closing than opening, the head motion's amplitudes and rates and
// the camera and light ranges are assumptions: small enough that the face stays in frame
// and reads as the same view, large enough to be seen.
#pragma once

#include "face/mesh.h"
#include "render/render.h"

#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace phonoscope::render {

// One axis of the head motion: two sines.
struct Sway {
  float amplitude = 0;              // a (degrees for a turn, mm for a shift); the second sine has 0.35 a
  std::array<float, 2> frequency_hz{};
  std::array<float, 2> phase{};     // radians
};

struct Variation {
  std::uint64_t seed = 0;  // 0: none
  CameraOffset camera;
  Lighting light;
  std::array<Sway, 6> head;  // yaw, pitch, roll (degrees), x, y, z (mm)
  double blinks_per_minute = 0;  // 0: no blinks
  double blink_s = 0.12;         // one blink's length
};

// The variation of `seed` (0..face::kMaxSeed; throws std::runtime_error past it).
Variation variationFromSeed(std::uint64_t seed);

// The camera and the light of `variation` set in `options`.
void applyVariation(const Variation& variation, RenderOptions& options);

// The head's rigid motion at `time_s` (face frame to face frame; identity for seed 0),
// for moveHead.
glm::mat4 headMotionAt(const Variation& variation, double time_s);

// Where the eyes look so that they meet the camera of `options` (the first of its view's
// cameras: the split view's front one) while the head is moved by `motion`: the camera's
// centre brought into the head's own frame,
//
//   g = motion^-1 c,   c = -R^T t for the camera's view transform [R | t].
glm::vec3 gazeTarget(const RenderOptions& options, const glm::mat4& motion = glm::mat4(1.f));

// `mesh` with its head moved by `motion` and its shoulders kept still, the neck bending
// between: each point p (face frame, mm) goes to
//
//   p' = (1 - w) p + w M p,   w = smoothstep(-95, -60, p.y),
//
// all of the motion above the jaw's underside (y -60), none from the collar down (y -95,
// face/detail/shoulders.h); normals blended likewise and renormalised.
void moveHead(face::TriangleMesh& mesh, const glm::mat4& motion);

// When each blink starts, over the first `duration_s` seconds (none for seed 0).
std::vector<double> blinkStarts(const Variation& variation, double duration_s);

// The lids' closure (0 open .. 1 shut) at `time_s` from the blinks that start at `starts`.
double blinkAt(const Variation& variation, const std::vector<double>& starts, double time_s);

// {"seed", "camera": {azimuth_deg, elevation_deg, distance_scale}, "light": {azimuth_deg,
//  elevation_deg, tint}, "head": [{amplitude, frequency_hz, phase} x 6 (yaw, pitch, roll,
//  x, y, z)], "blinks_per_minute", "blink_s"}.
nlohmann::json variationJson(const Variation& variation);

}  // namespace phonoscope::render
