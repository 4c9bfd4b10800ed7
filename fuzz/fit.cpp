// The fit file reader (sync --fit): keys read become tension tracks, evaluated on their
// frames.
#include "fuzz/fuzz.h"
#include "speechmap/fitted.h"

namespace {

void readFit(const std::uint8_t* data, std::size_t size) {
  using namespace phonoscope;
  const std::vector<speechmap::FittedKey> keys = speechmap::parseFittedKeys(fuzz::text(data, size), "fit.json");
  speechmap::fittedKeysFps(keys);
  for (const auto& [name, track] : speechmap::fittedTracks(keys, -1))
    for (const speechmap::FittedKey& k : keys) {
      const double tension = track.evaluate(k.frame);
      fuzz::require(tension >= -1e-9 && tension <= 1 + 1e-9);
    }
}

}  // namespace

PHONOSCOPE_FUZZ_TARGET(readFit)
