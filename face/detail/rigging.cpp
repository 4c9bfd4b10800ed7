#include "face/detail/rigging.h"

#include "face/face_model.h"

#include <algorithm>

namespace phonoscope::face {

namespace {

int parameterIndex(const Rig& rig, const std::string& name) {
  auto names = rig.parameters();
  return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
}

// A part whose points all follow the jaw by one share, without protrusion.
Deformer oneJawShare(const Rig& rig, const TriangleMesh& mesh, double jaw) {
  const size_t n = mesh.positions.size();
  return Deformer(rig, restPositions(mesh), std::vector<double>(n, jaw), std::vector<double>(n, 0.0));
}

}  // namespace

HeadRigging::HeadRigging(const Head& head, const Rig& rig)
    : lips(rig, rig.lips.control, rig.lip_jaw_weight, rig.lip_protrusion_weight),
      skin(rig, restPositions(head.skin.mesh), head.skin.weights),
      cavity(rig, restPositions(head.cavity.mesh), head.cavity.weights),
      lower_teeth(oneJawShare(jawOnly(rig), head.teeth.lower, 1.0)),
      tongue(oneJawShare(jawOnly(rig), head.tongue.rest, 1.0)),
      tongue_tip_up(oneJawShare(jawOnly(rig), head.tongue.tip_up, 1.0)),
      tongue_out(oneJawShare(jawOnly(rig), head.tongue.out, 1.0)),
      rest_width(mouthWidth(rig, rig.lips.control.data())),
      jaw(parameterIndex(rig, "jaw")),
      blink(parameterIndex(rig, "blink")),
      pupil(parameterIndex(rig, "pupil")),
      tip_up(parameterIndex(rig, "tongue_tip_up")),
      out(parameterIndex(rig, "tongue_out")),
      parameters(rig.parameters()),
      lip_patches_(rig.lips) {
  tessellation(PoseOptions{}.lip_samples);
}

std::shared_ptr<const LipTessellation> HeadRigging::tessellation(int n) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& kept = tessellations_[n];
  if (!kept) kept = std::make_shared<const LipTessellation>(lip_patches_, n);
  return kept;
}

}  // namespace phonoscope::face
