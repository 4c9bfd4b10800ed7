// The procedural head's skin (SPEC 2.7, 10): the sculpted shape of face/head_shape.h sampled
// on a latitude-longitude grid about a point inside the head, with three slits in the grid
// opened into the mouth hole and the two almond eye openings. The mouth hole's ring lies on
// the rig's lip outer boundary at rest, so the lips stitch into it; near the ring the skin's
// jaw and protrusion weights blend into the lips' own, so skin and lips move together.
#pragma once

#include "face/head_shape.h"
#include "face/mesh.h"
#include "face/rig.h"

#include <array>
#include <vector>

namespace phonoscope::face {

struct HeadOptions {
  // The mouth ring is the lip outer boundary sampled at m points per patch side (4(m-1)
  // vertices); the face's column spacing follows from it (corner to corner in 2(m-1) steps).
  int mouth_ring_samples = 8;
  double face_row_step_deg = 2.0;  // row spacing over the face, seen from inside the head
  double back_step_deg = 7.0;      // spacing toward the back of the head and the poles
  HeadProportions proportions;
};

// One eye opening: the lid margins meet at the canthi.
struct EyeOpening {
  Eigen::Vector3d centre{0, 0, 0};     // the eyeball's centre
  std::vector<unsigned> upper, lower;  // margins, inner to outer canthus; both start and end
                                       // at the same canthus vertices
  std::vector<unsigned> lid;           // upper-lid skin that follows a blink (margin included)
  std::vector<int> lid_column;         // per lid vertex: the index in `upper` it follows
  std::vector<float> lid_weight;       // per lid vertex: share of the lid's closing rotation
  bool forward = true;                 // skin triangles run along `upper` in its order
};

struct Skin {
  TriangleMesh mesh;                 // rest positions, material Skin
  int ring_samples = 8;              // m
  std::vector<unsigned> mouth_ring;  // 4(m-1) vertices in LipSurface::outer_ring's order
  bool ring_forward = true;          // skin triangles run along mouth_ring in its order
  // For lips tessellated at another rate than m: the skin without the triangles touching
  // the ring (ring_triangle), whose edge around the mouth is mouth_band (in ring order).
  std::vector<bool> ring_triangle;
  std::vector<unsigned> mouth_band;
  bool band_forward = true;          // the remaining skin runs along mouth_band in its order
  std::array<EyeOpening, 2> eyes;    // left (+x), right
  std::vector<double> jaw_weight, protrusion_weight;  // per vertex, the lips' at the ring
  // Where the muscles act (the face, fading out toward the ears): per vertex 1 .. 0, and
  // the vertices where it is above 0. Behind, the jaw alone moves the skin.
  std::vector<double> muscle_share;
  std::vector<unsigned> muscled;
};

// The skin of `shape` with its mouth ring on `rig`'s rest lips. Throws on options out of
// range (ring samples 3..32, steps 0.5..20 degrees).
Skin buildSkin(const HeadShape& shape, const HeadOptions& options, const Rig& rig);

}  // namespace phonoscope::face
