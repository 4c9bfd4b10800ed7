// The face model: a rest head (skin mesh with a mouth hole, eyes, teeth, mouth cavity) and
// the rig that moves it. Posing evaluates the rig on the lip patches' control points and
// on the head's vertices (SPEC 2.5 order: jaw, muscles, protrusion), then tessellates the
// lips and stitches them into the skin so the seam is closed at every resolution.
#pragma once

#include "face/head.h"
#include "face/mesh.h"
#include "face/pose.h"
#include "face/rig.h"

#include <glm/vec3.hpp>

#include <array>
#include <map>
#include <memory>
#include <string>

namespace phonoscope::face {

struct PoseOptions {
  int lip_samples = 8;               // n: each lip patch is evaluated on an n x n grid
  glm::vec3 focus{0.f, 60.f, 600.f}; // point both eyes converge on (mm, face frame)
};

struct HeadRigging;  // the head's parts bound to a rig (face/head_model.h)

// The head without the lips: skin with a mouth-hole ring, eyes, teeth, cavity.
struct Head {
  TriangleMesh skin;                 // rest positions; the mouth ring is open
  std::vector<unsigned> mouth_ring;  // skin vertex indices around the hole, in order
  TriangleMesh upper_teeth, lower_teeth, cavity;
  glm::vec3 eye_centre_l{}, eye_centre_r{};
  float eye_radius = 12.f;

  // mouth_ring and cavity_ring sample the lip boundary and the inner lip lines at this many
  // points per lip patch side (4(m-1) vertices each, in LipSurface::outer_ring's order).
  int ring_samples = 8;
  bool ring_forward = true;           // skin triangles run along mouth_ring in its order
  std::vector<unsigned> cavity_ring;  // cavity vertices on the inner lip lines
  bool cavity_ring_forward = true;
  // Lips at another rate than m are zipped to the next loop out in the skin (and the next
  // ring back in the cavity), the triangles between that and the ring left out.
  std::vector<bool> skin_ring_triangle;
  std::vector<unsigned> mouth_band, cavity_band;
  bool band_forward = true, cavity_band_forward = true;
  size_t cavity_front_triangles = 0;
  std::array<EyeOpening, 2> eyes;     // left (+x), right: lid margins and the lids' blink
  std::vector<double> skin_jaw_weight, skin_protrusion_weight;  // per skin vertex
  std::vector<double> skin_muscle_share;  // per skin vertex: 1 where the muscles act .. 0
  std::vector<unsigned> skin_muscled;     // the skin vertices with a share above 0
  std::vector<double> cavity_jaw_weight, cavity_protrusion_weight, cavity_muscle_share;
  TriangleMesh brows;                     // material Brow, on the skin above the eyes
  std::map<std::string, Vec3> landmarks;  // the head's own, under the rig's names
  // Deformers and lip tessellation for the rig the head was built with (bindHead).
  std::shared_ptr<const HeadRigging> rigging;
};

struct FaceModel {
  Head head;
  Rig rig;
};

// The project's own procedural head with the default rig (SPEC 10 proportions).
FaceModel defaultFace();

// The posed face as one mesh for rendering or export. Throws on an unknown parameter
// name or a value outside 0..1 (or not finite).
TriangleMesh poseMesh(const FaceModel& face, const Pose& pose, const PoseOptions& options = {});

}  // namespace phonoscope::face
