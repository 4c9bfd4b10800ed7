// The audio exposure sheet (thesis 5.3.1): one row per frame with its time, the accent mark
// (the accent's strength, '-' for none), the pause and voicing marks and the opening.
#include "audio/audio.h"

#include "common/frames.h"

#include <algorithm>
#include <cstdio>

namespace phonoscope::audio {
namespace {

// Whether the middle of frame n lies inside one of the intervals.
bool covers(const std::vector<Interval>& intervals, int frame, double fps) {
  double middle = (frame + 0.5) / fps;
  for (const Interval& i : intervals)
    if (i.start_s <= middle && middle < i.end_s) return true;
  return false;
}

}  // namespace

std::string exposureSheet(const Analysis& a) {
  std::string out = "frame\ttime_s\taccent\tpause\tvoiced\topening\n";
  const int frames = common::frameCount(a.duration_s, a.fps);
  size_t next_accent = 0;
  char row[128];
  for (int n = 0; n < frames; ++n) {
    double strength = -1;  // strongest accent on this frame
    for (; next_accent < a.accents.size() && a.accents[next_accent].frame <= n; ++next_accent)
      if (a.accents[next_accent].frame == n)
        strength = std::max(strength, a.accents[next_accent].strength);
    char accent[16] = "-";
    if (strength >= 0) std::snprintf(accent, sizeof accent, "%.2f", strength);
    double opening = n < static_cast<int>(a.opening.size()) ? a.opening[n] : 0.0;
    std::snprintf(row, sizeof row, "%d\t%.4f\t%s\t%s\t%s\t%.3f\n", n, n / a.fps, accent,
                  covers(a.pauses, n, a.fps) ? "pause" : "-",
                  covers(a.voiced, n, a.fps) ? "voiced" : "-", opening);
    out += row;
  }
  return out;
}

}  // namespace phonoscope::audio
