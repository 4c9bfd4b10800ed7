// A pose of the face: named tensions in 0..1 (SPEC 2.1). A name that is absent is at rest.
// The mouth set of SPEC 2.1 is what the fit solves for; the rig may drive more muscles
// (brows, levator, mentalis...) and the eyes (`blink`, `pupil`) by the same kind of name.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace phonoscope::face {

using Pose = std::map<std::string, double>;

// jaw, orbicularis_oris, zygomatic_major_l, zygomatic_major_r, depressor_anguli_l,
// depressor_anguli_r, risorius_l, risorius_r: the fitted mouth parameters, in this order.
const std::vector<std::string>& mouthParameters();

// The six universal expressions of thesis 4.6 (Ekman): happy, sad, angry, surprise,
// fear, disgust. Throws on an unknown name.
const std::vector<std::string>& expressionNames();
Pose expressionPose(const std::string& name);

}  // namespace phonoscope::face
