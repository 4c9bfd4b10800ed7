// The Bezier-patch mouth (thesis 5.10, A.6; SPEC 2.6): four bicubic patches, upper and
// lower lip, each in a right and a left half. A patch's u runs from the lip centre (u=0)
// to the corner (u=1); its v from the outer boundary on the skin (v=0), over the
// vermilion, to the inner lip line where the lips meet (v=1). Neighbouring patches share
// control points (the centre column between halves, the corner column between upper and
// lower), so the surface is C0 by construction and G1 across the centre at rest.
//
// A patch point is the tensor-product Bernstein sum (thesis A.6)
//
//   S(u, v) = sum_{j=0..3} sum_{i=0..3} B_i(u) B_j(v) P_ji,   B_k(t) = C(3,k) t^k (1-t)^(3-k),
//
// so a point at fixed (u, v) is a fixed blend of control points (patchBlend): the lips,
// the seams and the fitted mouth model evaluate poses as weighted sums of them.
#pragma once

#include "face/mesh.h"

#include <Eigen/Core>

#include <array>
#include <utility>
#include <vector>

namespace phonoscope::face {

enum LipPatch { kUpperRight = 0, kUpperLeft = 1, kLowerRight = 2, kLowerLeft = 3 };

struct LipPatches {
  std::vector<Eigen::Vector3d> control;        // unique control points (rest)
  std::array<std::array<int, 16>, 4> patches;  // control index of patch p at row j (v), column i (u): [j*4+i]
};

// Index of the control point at row j, column i of a patch.
inline int controlIndex(const LipPatches& lips, int patch, int j, int i) {
  return lips.patches[patch][j * 4 + i];
}

// Cubic Bernstein weights B_0..B_3 at t.
template <class T>
std::array<T, 4> bernstein(const T& t) {
  T s = T(1.0) - t;
  return {s * s * s, T(3.0) * s * s * t, T(3.0) * s * t * t, t * t * t};
}

// The 16 terms of S(u, v): term(control index, B_i(u) B_j(v)) for j, then i, from 0 to 3.
template <class Term>
void forEachPatchTerm(const LipPatches& lips, int patch, double u, double v, Term&& term) {
  const auto bu = bernstein(u), bv = bernstein(v);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) term(controlIndex(lips, patch, j, i), bu[i] * bv[j]);
}

// The patch surface at (u, v) from (posed) control points.
template <class T>
Eigen::Matrix<T, 3, 1> evaluatePatch(const LipPatches& lips, const Eigen::Matrix<T, 3, 1>* control,
                                     int patch, double u, double v) {
  Eigen::Matrix<T, 3, 1> p = Eigen::Matrix<T, 3, 1>::Zero();
  forEachPatchTerm(lips, patch, u, v, [&](int index, double w) { p += control[index] * T(w); });
  return p;
}

// A point's blend of control points: (control index, weight) pairs, one per control
// point with a nonzero weight, by index. Points on shared boundaries blend the same
// control points with the same weights, whichever patch they are taken from.
using PatchBlend = std::vector<std::pair<int, double>>;
PatchBlend patchBlend(const LipPatches& lips, int patch, double u, double v);

// The tessellated lips: n x n samples per patch, shared boundary samples merged.
struct LipSurface {
  TriangleMesh mesh;                // material Lip
  std::vector<unsigned> outer_ring; // v=0 samples, closed loop: right corner, upper lip to
                                    // the left corner, lower lip back (4(n-1) vertices)
  std::vector<unsigned> inner_upper, inner_lower;  // v=1 rows, right corner to left corner
                                                   // (2n-1 each; the corners are shared)
};

// The lips' tessellation at n >= 2 samples per patch side: the topology and each sample's
// blend of control points are fixed at construction (triangles oriented outward at rest),
// so evaluating a pose is a weighted sum per vertex.
class LipTessellation {
 public:
  LipTessellation(const LipPatches& lips, int n);
  // The surface for posed control points (one per lips.control entry), with normals.
  LipSurface evaluate(const std::vector<Eigen::Vector3d>& control) const;

 private:
  std::vector<PatchBlend> blends_;  // per vertex
  LipSurface topology_;             // no positions yet
};

}  // namespace phonoscope::face
