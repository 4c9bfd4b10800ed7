#include "face/head.h"

#include "face/detail/brows.h"
#include "face/detail/hair.h"
#include "face/detail/head_shape.h"
#include "face/detail/rigging.h"
#include "face/detail/shoulders.h"

namespace phonoscope::face {

void bindHead(Head& head, const Rig& rig) { head.rigging = std::make_shared<const HeadRigging>(head, rig); }

Head buildHead(const HeadOptions& options, const Rig& rig) {
  const HeadShape shape(options.proportions);
  Head head;
  head.skin = buildSkin(shape, options, rig);
  head.eyes.centres = {shape.landmarks().at("eye_l"), shape.landmarks().at("eye_r")};
  head.eyes.radius = shape.eyeRadius();
  head.brows = buildBrows(head.skin.mesh, head.eyes);
  head.hair = buildHair(head.skin.mesh, options.proportions.face_length);
  head.shoulders = buildShoulders(shape);
  head.teeth = buildTeeth(rig);
  head.tongue = buildTongue(rig);
  head.cavity = buildCavity(rig, head.skin.mouth.samples);
  followSkin(head.skin, head.cavity);
  head.landmarks = shape.landmarks();
  head.skin.mesh.skin_tints = skinTints(head.skin.mesh.positions, head.landmarks, options.skin_tint);
  bindHead(head, rig);
  return head;
}

}  // namespace phonoscope::face
