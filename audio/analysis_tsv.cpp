// TSV form of an analysis: a header, then one row per accent (time_s, frame, strength, onset_s).
#include "audio/audio.h"

#include <cstdio>

namespace phonoscope::audio {

std::string analysisTsv(const Analysis& a) {
  std::string out = "time_s\tframe\tstrength\tonset_s\n";
  char row[64];
  for (const Accent& accent : a.accents) {
    std::snprintf(row, sizeof row, "%.4f\t%d\t%.3f\t%.4f\n", accent.time_s, accent.frame,
                  accent.strength, accent.onset_s);
    out += row;
  }
  return out;
}

}  // namespace phonoscope::audio
