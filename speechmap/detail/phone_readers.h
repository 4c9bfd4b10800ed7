// Internal to the phone readers (phonemes.cpp, cue_files.cpp): the check every reader makes
// of each interval's times, and what tells Rhubarb's TSV from a phone TSV.
#pragma once

#include "speechmap/phonemes.h"

#include <string>

namespace phonoscope::speechmap::detail {

// Checks each interval's times against itself and the interval before (silences
// included): finite, not negative, not ending before they start, not starting before the
// one before ends. Throws "where: problem".
class IntervalChecker {
 public:
  void check(const PhoneInterval& phone, const std::string& where);

 private:
  double previous_end_s_ = 0.0;
};

// Whether every line of `text` with anything on it is `NUMBER SHAPE`, a shape being a letter
// A-H or X (Rhubarb's TSV), and there is such a line.
bool isRhubarbTsv(const std::string& text);

}  // namespace phonoscope::speechmap::detail
