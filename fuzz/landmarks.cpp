// The landmarks reader (rig --landmarks): any bytes are read as named points with finite
// coordinates, or refused.
#include "face/character.h"
#include "fuzz/fuzz.h"

#include <cmath>

namespace {

void readLandmarksFile(const std::uint8_t* data, std::size_t size) {
  using namespace phonoscope;
  for (const auto& [name, p] : face::readLandmarks(fuzz::fileWith(data, size, "landmarks.json")))
    fuzz::require(!name.empty() && std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()));
}

}  // namespace

PHONOSCOPE_FUZZ_TARGET(readLandmarksFile)
