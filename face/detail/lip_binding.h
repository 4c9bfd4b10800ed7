// Internal to the face library (face/detail/). Binds a head's own lip vertices to the
// rig's Bezier lip patches, the free-form deformation of thesis 3.4 with the patches as
// the deforming surface: each vertex near the lips is given its closest point on the rest
// patches, parameters (p, u, v), and its offset from it,
//
//   o = x_rest - S_p(u, v; P_rest),
//
// and follows the posed patches as x = S_p(u, v; P_posed) + o. A vertex's share b of that
// motion falls from 1 on the lips to 0 a few millimetres off them,
//
//   b = 1 - smoothstep(near_mm, far_mm, |o|),
//
// and the rest of its motion is the rig's on the skin (x = (1 - b) x_skin + b x_lips).
#pragma once

#include "face/lips.h"
#include "face/mesh.h"

#include <Eigen/Core>

#include <vector>

namespace phonoscope::face {

struct LipBindingOptions {
  double near_mm = 1.5;  // offsets up to this follow the lips fully
  double far_mm = 6.0;   // offsets from this on do not follow them at all
};

struct BoundVertex {
  unsigned vertex = 0;
  int patch = 0;       // LipPatch
  double u = 0, v = 0;
  Eigen::Vector3d offset{0, 0, 0};
  double share = 0;    // b, in (0, 1]
};

// The closest point of the rest patches to `point`, preferring a patch whose outward
// normal agrees with `normal` (so a vertex of the upper lip's inner face binds to the
// upper lip even where the closed lips touch).
struct PatchPoint {
  int patch = 0;
  double u = 0, v = 0;
  Eigen::Vector3d position{0, 0, 0};
};
class PatchProjector {
 public:
  explicit PatchProjector(const LipPatches& lips);
  // side: +1 the upper lip's patches only, -1 the lower's, 0 any.
  PatchPoint closest(const Eigen::Vector3d& point, const Eigen::Vector3d& normal, int side = 0) const;

 private:
  struct Sample {
    int patch;
    double u, v;
    Eigen::Vector3d position, normal;
  };
  PatchPoint refine(const Sample& start, const Eigen::Vector3d& point) const;
  const LipPatches& lips_;
  std::vector<Sample> samples_;
};

// The vertices of `mesh` (rest, face frame, normals filled) within far_mm of the patches;
// `side` (per vertex, or empty) keeps a vertex to the upper (+1) or lower (-1) lip.
std::vector<BoundVertex> bindLips(const LipPatches& lips, const TriangleMesh& mesh, const std::vector<int>& side = {},
                                  const LipBindingOptions& options = {});

// A bound vertex's lip position for posed control points.
Eigen::Vector3d boundPosition(const LipPatches& lips, const std::vector<Eigen::Vector3d>& control,
                              const BoundVertex& bound);

}  // namespace phonoscope::face
