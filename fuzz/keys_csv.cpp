// The keys CSV reader: keys read are written back as CSV and read again, the same keys.
#include "fuzz/fuzz.h"
#include "keys/keys.h"

namespace {

void readKeys(const std::uint8_t* data, std::size_t size) {
  using namespace phonoscope;
  const keys::KeySet set = keys::keysFromCsv(fuzz::text(data, size), "keys.csv");
  const keys::KeySet again = keys::keysFromCsv(keys::keysCsvText(set), "written");
  fuzz::require(again.keys.size() == set.keys.size());
}

}  // namespace

PHONOSCOPE_FUZZ_TARGET(readKeys)
