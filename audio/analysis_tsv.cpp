// TSV form of an analysis: a header, then one row per accent (time_s, frame, strength).
#include "audio/audio.h"

#include <cstdio>

namespace phonoscope::audio {

std::string analysisTsv(const Analysis& a) {
  std::string out = "time_s\tframe\tstrength\n";
  char row[64];
  for (const Accent& accent : a.accents) {
    std::snprintf(row, sizeof row, "%.4f\t%d\t%.3f\n", accent.time_s, accent.frame,
                  accent.strength);
    out += row;
  }
  return out;
}

}  // namespace phonoscope::audio
