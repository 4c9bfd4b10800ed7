// Internal to the face library (face/detail/). The seams of the posed face (SPEC 2.6):
// closed rings of samples along the lips' curves, taken at different rates (the skin's
// mouth ring and the cavity's front ring at their fixed m, the tessellated lips at any
// n), and the zipper strips of triangles that close them, so a seam has no gap and no
// T-junction at any tessellation level.
#pragma once

#include "face/lips.h"
#include "face/rig.h"

#include <glm/vec3.hpp>

#include <vector>

namespace phonoscope::face {

// The k-th of 4(m-1) samples around the mouth in LipSurface::outer_ring's order: the upper
// lip from the right corner (ring position s = 0) to the left corner (s = 2), then the
// lower lip back to the right corner (s -> 4); s = k / (m-1).
struct RingSample {
  int patch;
  double u;
};
RingSample ringSample(int k, int m);

// That sample's blend of control points at patch row v (0: outer boundary, 1: inner line).
PatchBlend ringBlend(const LipPatches& lips, int k, int m, double v);

// That sample on the rig's rest lips, with the lips' jaw and protrusion weights there.
struct RingPoint {
  Vec3 position = Vec3::Zero();
  double jaw = 0, protrusion = 0;
};
RingPoint ringPoint(const Rig& rig, int k, int m, double v);

// Where a part of the head (the skin, the cavity) meets the lips: its ring of 4(m-1)
// vertices on a lip line at the rest samples above. Lips tessellated at n = m take the
// ring's place; at another n the strip of the part's triangles touching the ring is left
// out and its other edge, the band, is zipped to the lips' samples.
struct LipSeam {
  int samples = 8;               // m
  std::vector<unsigned> ring;    // in ring order
  std::vector<bool> strip;       // per triangle of the part
  std::vector<unsigned> band;    // in ring order
  bool band_forward = true;      // the triangles off the strip run along band in its order
};

// The part's triangles off the seam's strip.
std::vector<glm::uvec3> offStrip(const LipSeam& seam, const std::vector<glm::uvec3>& triangles);

// The closed loop of a lip surface's inner lines in ring order: inner_upper, then
// inner_lower back from the left corner (4(n-1) vertices).
std::vector<unsigned> innerRing(const LipSurface& lips);

// The mean of a loop's positions.
glm::vec3 loopCentre(const std::vector<unsigned>& loop, const std::vector<glm::vec3>& positions);

// Appends the triangles that close the strip between two closed loops a and b, given the
// loops' positions sa, sb along them (ascending, within one period from sa[0]; vertices
// the loops share must have equal positions): a merge that advances the loop whose next
// vertex comes first. a_forward tells whether the triangles on a's side run along a in its
// order; the strip is wound to match.
void zipLoops(const std::vector<unsigned>& a, const std::vector<double>& sa, bool a_forward,
              const std::vector<unsigned>& b, const std::vector<double>& sb, double period,
              std::vector<glm::uvec3>& out);

// zipLoops for two rings in ring order, a with 4(ma-1) and b with 4(mb-1) vertices, at
// ring positions k / (m-1).
void zipRings(const std::vector<unsigned>& a, int ma, bool a_forward,
              const std::vector<unsigned>& b, int mb, std::vector<glm::uvec3>& out);

// zipLoops for a band around the lips' loop (both in ring order), placed by their angles
// about the loop's centre (anglesAround).
void zipAround(std::vector<unsigned> band, bool band_forward, std::vector<unsigned> loop,
               const std::vector<glm::vec3>& positions, std::vector<glm::uvec3>& out);

// A loop's positions around the mouth: its angle about `centre` in the frontal plane,
// measured from the right corner's side (-x) over the upper lip, unwrapped from the vertex
// nearest `start` (the loop rotated to begin there); for zipping loops in ring order.
std::vector<double> anglesAround(std::vector<unsigned>& loop, const std::vector<glm::vec3>& positions,
                                 const glm::vec3& centre, double start);

}  // namespace phonoscope::face
