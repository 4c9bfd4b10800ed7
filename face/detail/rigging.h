// Internal to the face library (face/detail/). A head's parts bound to one rig (SPEC 2.5),
// built once and shared by every pose: the lips' control points, the skin (all muscles
// over the face, the jaw alone toward the back), the cavity (all muscles near the lips,
// the jaw alone deeper in) and the lower teeth (the jaw, weight 1) each move by a deformer,
// the tongue's rest and target shapes by the jaw (weight 1); the upper teeth stay; the
// brows ride on the posed skin (face/detail/skin_layer.h). The lips' tessellations are kept per sample rate.
#pragma once

#include "face/detail/deformer.h"
#include "face/lips.h"

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace phonoscope::face {

struct Head;

struct HeadRigging {
  HeadRigging(const Head& head, const Rig& rig);
  Deformer lips;
  BlendedDeformer skin, cavity;
  Deformer lower_teeth;
  Deformer tongue, tongue_tip_up, tongue_out;  // the jaw on the tongue's rest and target shapes
  double rest_width;                    // W at rest (mouthWidth)
  int jaw, blink, pupil, tip_up, out;   // indices in rig.parameters() (jaw, .., tongue_tip_up, tongue_out)
  std::vector<std::string> parameters;  // the bound rig's, to catch a head posed with another

  // The lips' tessellation at n samples per patch side, made on first use and kept.
  std::shared_ptr<const LipTessellation> tessellation(int n) const;

 private:
  LipPatches lip_patches_;
  mutable std::mutex mutex_;
  mutable std::map<int, std::shared_ptr<const LipTessellation>> tessellations_;
};

}  // namespace phonoscope::face
