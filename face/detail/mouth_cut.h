// Internal to the face library (face/detail/). The contact line of a head whose lips
// touch (issue 13): the line between the mouth corners where the upper lip meets the
// lower, found on the mesh near the placed rig's inner lip line (the lip patches at v = 1)
// when the head has no open slit there. A head closes its mouth in one of two ways:
//
//  - twins: the lips' inner lines are two rows of distinct vertices lying on each other
//    (each row running on into a mouth bag behind, as the procedural head's export at rest
//    does); the line is the vertices that have a twin at their position facing the other
//    way (n_a . n_b < 0);
//  - fold: the lips share the line's vertices, the surface folding there from the upper
//    lip's inner face into the lower's; the line is the longest chain of fold edges, edges
//    whose two triangles turn sharply (n_1 . n_2 < fold_cosine: more than 70 degrees).
//
// A fold is cut open into a slit (cutMouth): each inner vertex of the chain is duplicated
// and the triangles of its fan below the chain (the lower lip's side) take the copy; the
// chain's ends, the mouth corners, stay shared, so the mesh stays manifold. UVs are per
// triangle corner and go with their triangles.
#pragma once

#include "face/mesh.h"
#include "face/rig.h"

#include <vector>

namespace phonoscope::face {

// A cut: vertex k of `vertices` gets a copy, vertex n + k of the cut mesh (n the vertices
// before it), taken by the corners on it of the triangles in `triangles`.
struct MouthCut {
  std::vector<unsigned> vertices;
  std::vector<unsigned> triangles;
  bool empty() const { return vertices.empty(); }
};

struct ContactLine {
  std::vector<unsigned> vertices;  // on the line (for a fold: the upper side's, before the cut)
  MouthCut cut;                    // empty for twins
};

struct ContactLineOptions {
  double reach = 0.25;         // of the mouth width: how far from the rig's inner lip line the line may lie
  double twin = 1e-3;          // of the mouth width: vertices this close are twins
  double min_span = 0.5;       // of the mouth width: the line must run at least this far across
  double fold_cosine = 0.35;   // a fold edge's triangles' normals: n_1 . n_2 below this (the surface turns by 70+ degrees)
};

// The contact line of `head` (face frame) for the placed `rig`; no vertices when the head
// has an open slit near the rig's inner lip line, or neither twins nor a fold spanning the
// mouth.
ContactLine findContactLine(const TriangleMesh& head, const Rig& rig, const ContactLineOptions& options = {});

// The mouth's inside behind touching lips (a bag, teeth, a tongue): the vertices within the
// mouth's reach (between the corners, from 0.4 of its width above the line to a half
// below) at least 1 mm behind the line that something hides from the front (a ray toward
// +z meets the mesh). None without a line.
std::vector<unsigned> mouthInterior(const TriangleMesh& head, const Rig& rig, const ContactLine& line);

// Applies `cut` to `mesh` (positions, normals, materials and vertex colours copied). Throws
// std::invalid_argument on an index out of the mesh.
void cutMouth(TriangleMesh& mesh, const MouthCut& cut);

}  // namespace phonoscope::face
