// The viseme table reader (sync --visemes): a table read gives each class a preset of
// tensions in 0..1.
#include "fuzz/fuzz.h"
#include "speechmap/visemes.h"

namespace {

void readVisemes(const std::uint8_t* data, std::size_t size) {
  using namespace phonoscope;
  const speechmap::VisemeTable table = speechmap::parseVisemeTable(fuzz::text(data, size), "visemes.json");
  for (const char* phone : {"AA", "M", "F", "sil", "rest"})
    for (const auto& [name, tension] : table.preset(table.classOf(phone))) fuzz::require(tension >= 0 && tension <= 1);
}

}  // namespace

PHONOSCOPE_FUZZ_TARGET(readVisemes)
