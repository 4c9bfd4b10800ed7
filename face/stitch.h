// The seams of the posed face (SPEC 2.6): closed rings of samples along the lips' curves,
// taken at different rates (the skin's mouth ring and the cavity's front ring at their
// fixed m, the tessellated lips at any n), closed by a zipper strip of triangles so the
// seam has no gap and no T-junction at any tessellation level.
#pragma once

#include "face/lips.h"

#include <glm/vec3.hpp>

#include <utility>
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
std::vector<std::pair<int, double>> ringBlend(const LipPatches& lips, int k, int m, double v);

// The closed loop of a lip surface's inner lines in ring order: inner_upper, then
// inner_lower back from the left corner (4(n-1) vertices).
std::vector<unsigned> innerRing(const LipSurface& lips);

// Appends the triangles that close the strip between two closed rings along the same
// curve: a with 4(ma-1) and b with 4(mb-1) vertices in ring order; samples at the same ring
// position must already be one vertex. a_forward tells whether the triangles on a's side
// run along a in its order; the strip's triangles are wound to match.
void zipRings(const std::vector<unsigned>& a, int ma, bool a_forward,
              const std::vector<unsigned>& b, int mb, std::vector<glm::uvec3>& out);

// Whether some triangle contains the directed edge from -> to.
bool hasDirectedEdge(const std::vector<glm::uvec3>& triangles, unsigned from, unsigned to);

}  // namespace phonoscope::face
