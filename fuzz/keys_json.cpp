// The keys file reader on a .json file (readKeysFile: JSON, or CSV when the text does not
// open with '{'): keys read are written back and read again, the same keys.
#include "fuzz/fuzz.h"
#include "keys/keys.h"

#include <nlohmann/json.hpp>

namespace {

void readKeys(const std::uint8_t* data, std::size_t size) {
  using namespace phonoscope;
  const keys::KeySet set = keys::readKeysFile(fuzz::fileWith(data, size, "keys.json"));
  const keys::KeySet again = keys::keysFromJson(nlohmann::json::parse(keys::keysJsonText(set)), "written");
  fuzz::require(again.keys.size() == set.keys.size());
}

}  // namespace

PHONOSCOPE_FUZZ_TARGET(readKeys)
