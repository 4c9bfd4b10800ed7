// The Praat TextGrid reader (sync --phonemes): phones read are in order, inside their times.
#include "fuzz/fuzz.h"
#include "speechmap/phonemes.h"

namespace {

void readTextGrid(const std::uint8_t* data, std::size_t size) {
  using namespace phonoscope;
  double end_s = 0;
  for (const speechmap::PhoneInterval& p : speechmap::parseTextGrid(fuzz::text(data, size), "phones.TextGrid")) {
    fuzz::require(p.start_s >= end_s - 1e-6 && p.end_s >= p.start_s);
    end_s = p.end_s;
  }
}

}  // namespace

PHONOSCOPE_FUZZ_TARGET(readTextGrid)
