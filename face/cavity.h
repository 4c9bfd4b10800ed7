// The mouth cavity (SPEC 2.6): a dark bag behind the lips, from their inner lines back past
// the teeth to the throat. Its front ring lies on the inner lip lines (upper and lower
// halves meet there at rest, so the closed mouth is sealed); its lower half turns with the
// jaw, so it shows as a dark opening, with the teeth inside, when the mouth opens.
#pragma once

#include "face/mesh.h"
#include "face/rig.h"

#include <vector>

namespace phonoscope::face {

struct Cavity {
  TriangleMesh mesh;               // material Cavity, rest positions
  int ring_samples = 8;            // m: the front ring has 4(m-1) vertices in ring order
  std::vector<unsigned> ring;      // front ring (stitch.h's order), vertices of mesh
  bool ring_forward = true;        // whether the bag's triangles run along ring in its order
  // For lips tessellated at another rate than m: the bag without its first strip (the
  // triangles [0, front_triangles)), whose front edge is band (the ring behind, same order).
  std::vector<unsigned> band;
  bool band_forward = true;
  size_t front_triangles = 0;
  std::vector<double> jaw_weight;  // per vertex: the lips' at the front, 0 upper, 1 lower
  std::vector<double> protrusion_weight;
  std::vector<double> muscle_share;  // per vertex: 1 at the front (moves like the lips) .. 0
};

// The bag for `rig`'s rest lips with its front ring at m samples per lip patch side.
Cavity buildCavity(const Rig& rig, int m);

}  // namespace phonoscope::face
