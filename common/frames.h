// Time in frames, one rule for every command: frame n spans [n / fps, (n + 1) / fps)
// seconds, counted from 0, so the frames of a sound of d seconds are those that start
// before it ends.
#pragma once

namespace phonoscope::common {

// The frame holding time t: floor(t * fps), with a nanosecond's slack for times written
// as frame / fps.
int frameAt(double time_s, double fps);

// The frames covering a duration: ceil(d * fps), less a millionth of a frame so that
// d = n / fps written in decimal is n frames; 0 for d <= 0.
int frameCount(double duration_s, double fps);

}  // namespace phonoscope::common
