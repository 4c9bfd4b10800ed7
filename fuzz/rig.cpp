// The rig reader (pose --rig, fit --rig): a rig read is written back and read again, and
// makes a mouth model that measures its rest pose.
#include "fuzz/fuzz.h"
#include "face/measurements.h"
#include "face/mouth_model.h"
#include "face/rig.h"

#include <cmath>

namespace {

void readRig(const std::uint8_t* data, std::size_t size) {
  using namespace phonoscope;
  const face::Rig rig = face::rigFromJson(fuzz::text(data, size), "rig.json");
  face::rigFromJson(face::rigToJson(rig), "written");
  const face::MouthModel model(rig);
  fuzz::require(std::isfinite(face::measureMouth(model, {}).width_mm));
}

}  // namespace

PHONOSCOPE_FUZZ_TARGET(readRig)
