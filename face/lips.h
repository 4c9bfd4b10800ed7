// The Bezier-patch mouth (thesis 5.10, A.6; SPEC 2.6): four bicubic patches, upper and
// lower lip, each in a right and a left half. A patch's u runs from the lip centre (u=0)
// to the corner (u=1); its v from the outer boundary on the skin (v=0), over the
// vermilion, to the inner lip line where the lips meet (v=1). Neighbouring patches share
// control points (the centre column between halves, the corner column between upper and
// lower), so the surface is C0 by construction and G1 across the centre at rest.
#pragma once

#include "face/mesh.h"

#include <Eigen/Core>

#include <array>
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

// Cubic Bernstein weights at t.
template <class T>
std::array<T, 4> bernstein(const T& t) {
  T s = T(1.0) - t;
  return {s * s * s, T(3.0) * s * s * t, T(3.0) * s * t * t, t * t * t};
}

// The patch surface at (u, v) from (posed) control points.
template <class T>
Eigen::Matrix<T, 3, 1> evaluatePatch(const LipPatches& lips, const Eigen::Matrix<T, 3, 1>* control,
                                     int patch, double u, double v) {
  auto bu = bernstein(u), bv = bernstein(v);
  Eigen::Matrix<T, 3, 1> p = Eigen::Matrix<T, 3, 1>::Zero();
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) p += control[controlIndex(lips, patch, j, i)] * T(bu[i] * bv[j]);
  return p;
}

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
  int samples() const { return n_; }
  // The surface for posed control points (one per lips.control entry), with normals.
  LipSurface evaluate(const std::vector<Eigen::Vector3d>& control) const;

 private:
  int n_;
  std::vector<std::vector<std::pair<int, double>>> blends_;  // per vertex
  LipSurface topology_;                                      // no positions yet
};

// One-off convenience: LipTessellation(lips, n).evaluate(control).
LipSurface tessellateLips(const LipPatches& lips, const std::vector<Eigen::Vector3d>& control, int n);

}  // namespace phonoscope::face
