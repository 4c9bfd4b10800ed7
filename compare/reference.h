// The reference a sync is scored against (SPEC 7): the actor's mouth traced on every frame
// (a keys file), carried into model space by the fit's own mapping (fitting/model_space.h),
// as a width and an inner opening per frame; and where the actor's /m b p/ fall.
#pragma once

#include "compare/compare.h"
#include "face/mouth_model.h"
#include "keys/keys.h"
#include "speechmap/phonemes.h"

#include <optional>
#include <string>
#include <vector>

namespace phonoscope::compare {

// The traced mouth on every frame, in model millimetres: width corner to corner (or the
// width measure), inner opening inner_2 over inner_6 (or the height measure). Frames
// without a key (no face found) hold the previous key's values. Throws "origin: problem"
// when the first frame has no mouth key, and as fitting::toModelSpace does.
MouthSeries referenceSeries(const keys::KeySet& keys, const face::MouthModel& model, const std::string& origin);

// The actor's mouth in the source frame, for the mouth view: a box 1.8 mouth widths wide
// (as the mouth view frames the model's) at 5:4, about the median mouth centre of the
// traced keys (pixels: x, y of the top left corner, width, height). None for keys in mm or
// without both corners.
struct PixelBox {
  double x = 0, y = 0, width = 0, height = 0;
};
std::optional<PixelBox> mouthCrop(const keys::KeySet& keys);

}  // namespace phonoscope::compare
