// The batch manifest reader on JSON lines (fuzz/manifest.h).
#include "fuzz/manifest.h"

namespace {

void readJsonLines(const std::uint8_t* data, std::size_t size) {
  phonoscope::fuzz::readManifest(data, size, "manifest.jsonl");
}

}  // namespace

PHONOSCOPE_FUZZ_TARGET(readJsonLines)
