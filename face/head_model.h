// The procedural head assembled and rigged: skin (face/head.h), teeth, mouth cavity and eyes
// bound to a rig by Deformers built once, and posing it into one closed mesh: the lips from
// the posed control points, zipped into the skin's mouth ring and the cavity's front ring at
// any lip tessellation, the eye sockets lined behind the lid margins, teeth and eyeballs.
#pragma once

#include "face/deformer.h"
#include "face/face_model.h"
#include "face/lips.h"

#include <array>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace phonoscope::face {

// The head's parts bound to one rig (SPEC 2.5): the lips' control points, the skin (all
// muscles over the face, the jaw alone toward the back), the cavity (all muscles near the
// lips, the jaw alone deeper in), the brows and the lower teeth (the jaw, weight 1) each
// move by a Deformer; the upper teeth stay.
struct HeadRigging {
  HeadRigging(const Head& head, const Rig& rig);
  Deformer lips, skin, skin_jaw, cavity, cavity_jaw, lower_teeth, brows;
  double rest_width;                 // corner to corner at rest
  // The lips' tessellation at n samples per patch side, made on first use and kept.
  std::shared_ptr<const LipTessellation> tessellation(int n) const;
  int blink, pupil;                  // indices in rig.parameters()
  std::vector<std::string> parameters;  // the bound rig's, to catch a head posed with another

 private:
  LipPatches lip_patches_;
  mutable std::mutex mutex_;
  mutable std::map<int, std::shared_ptr<const LipTessellation>> tessellations_;
};

// The head for `options` with its parts placed for `rig` and bound to it.
Head buildHead(const HeadOptions& options, const Rig& rig);

// (Re)binds a head's parts to a rig: call after changing the rig a head was built with.
void bindHead(Head& head, const Rig& rig);

// A procedural head for `options` with the default rig placed on its own landmarks
// (placeRig); at the default proportions, the default rig itself.
FaceModel makeFace(const HeadOptions& options);

// A posed face and where its parts lie in the mesh.
struct PosedFace {
  struct Part {
    unsigned first_vertex = 0, end_vertex = 0;
    size_t first_triangle = 0, end_triangle = 0;
  };
  TriangleMesh mesh;
  // The seams are triangles only: skin to lips (seam), lips to cavity (cavity_seam).
  Part lips, skin, seam, cavity, cavity_seam, linings, upper_teeth, lower_teeth, eyeballs, brows;
  std::vector<unsigned> lip_ring;   // the lips' outer ring (LipSurface::outer_ring's order)
  std::array<unsigned, 2> pupil{};  // the pupils' centres (left, right eye)
  std::array<std::vector<unsigned>, 2> upper_margin, lower_margin;  // lid margins, per eye
};

// poseMesh with the parts' places. Throws as poseMesh does, and on lip_samples outside
// 2..64.
PosedFace poseFace(const FaceModel& face, const Pose& pose, const PoseOptions& options = {});

}  // namespace phonoscope::face
