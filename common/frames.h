// Time in frames, one rule for every command: frame n spans [n / fps, (n + 1) / fps)
// seconds, counted from 0, so the frames of a sound of d seconds are those that start
// before it ends.
#pragma once

#include <string>

namespace phonoscope::common {

// The most frames a clip, a tracks file, keys or an analysis may span: 1,000,000 (11 hours
// at 25 fps).
inline constexpr int kMaxFrames = 1000000;

// Throws "WHAT: N frames, more than 1000000, the limit of a clip or track" when count is
// past kMaxFrames (count may be any size: it is checked before it is made an int).
void requireFrameLimit(double count, const std::string& what);

// The frame holding time t: floor(t * fps), with a nanosecond's slack for times written
// as frame / fps; +-2^30 for times far past every limit (-2^30 for NaN).
int frameAt(double time_s, double fps);

// The frames covering a duration: ceil(d * fps), less a millionth of a frame so that
// d = n / fps written in decimal is n frames; 0 for d <= 0. Throws (requireFrameLimit)
// for more than kMaxFrames: "D s at F fps: N frames, more than ...".
int frameCount(double duration_s, double fps);

}  // namespace phonoscope::common
