// The face model: a rest head (face/head.h: skin with a mouth hole, eyes, teeth, tongue,
// mouth cavity, brows) and the rig that moves it. Posing evaluates the rig on the lip patches'
// control points and on the head's vertices (SPEC 2.5 order: jaw, muscles, protrusion),
// then tessellates the lips and stitches them into the skin and the cavity, so both seams
// are closed at every lip resolution.
#pragma once

#include "face/head.h"
#include "face/mesh.h"
#include "face/pose.h"
#include "face/rig.h"

#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <vector>

namespace phonoscope::face {

struct PoseOptions {
  int lip_samples = 8;               // n: each lip patch is evaluated on an n x n grid
  glm::vec3 focus{0.f, 52.f, 1000.f};  // point both eyes converge on (mm, face frame): by
                                       // default the front view's camera (render::gazeTarget)
};

struct FaceModel {
  Head head;
  Rig rig;
};

// The project's own procedural head with the default rig (SPEC 10 proportions).
FaceModel defaultFace();

// A procedural head for `options` with the default rig placed on its own landmarks
// (placeRig); at the default proportions, the default rig itself.
FaceModel makeFace(const HeadOptions& options);

// The posed face as one mesh for rendering or export, the skin's rest tints copied onto
// its skin vertices (skin_tints; 1 elsewhere), never recomputed. Throws on an unknown parameter
// name or a value outside 0..1 (or not finite), and on lip_samples outside 2..64.
TriangleMesh poseMesh(const FaceModel& face, const Pose& pose, const PoseOptions& options = {});

// A posed face and where its parts lie in the mesh.
struct PosedFace {
  struct Part {
    unsigned first_vertex = 0, end_vertex = 0;
    size_t first_triangle = 0, end_triangle = 0;
  };
  TriangleMesh mesh;
  // The seams are triangles only: skin to lips (seam), lips to cavity (cavity_seam).
  Part lips, skin, seam, cavity, cavity_seam, linings, upper_teeth, lower_teeth, tongue, eyeballs, brows, hair, shoulders;
  std::vector<unsigned> lip_ring;   // the lips' outer ring (LipSurface::outer_ring's order)
  std::array<unsigned, 2> pupil{};  // the pupils' centres (left, right eye)
  std::array<std::vector<unsigned>, 2> upper_margin, lower_margin;  // lid margins, per eye
};

// poseMesh with the parts' places.
PosedFace poseFace(const FaceModel& face, const Pose& pose, const PoseOptions& options = {});

}  // namespace phonoscope::face
