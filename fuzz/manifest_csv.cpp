// The batch manifest reader on CSV (fuzz/manifest.h).
#include "fuzz/manifest.h"

namespace {

void readCsv(const std::uint8_t* data, std::size_t size) { phonoscope::fuzz::readManifest(data, size, "manifest.csv"); }

}  // namespace

PHONOSCOPE_FUZZ_TARGET(readCsv)
