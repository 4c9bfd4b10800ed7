#include "common/frames.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace phonoscope::common {

void requireFrameLimit(double count, const std::string& what) {
  if (!(count > kMaxFrames)) return;
  char text[64];
  std::snprintf(text, sizeof text, "%.0f frames, more than %d", count, kMaxFrames);
  throw std::runtime_error(what + ": " + text + ", the limit of a clip or track");
}

int frameAt(double time_s, double fps) {
  const double frame = std::floor(time_s * fps + 1e-9);
  constexpr double kFar = 1 << 30;  // past every limit, still an int
  if (!(frame >= -kFar)) return -int(kFar);  // NaN too
  return static_cast<int>(frame > kFar ? kFar : frame);
}

int frameCount(double duration_s, double fps) {
  if (!(duration_s > 0) || !(fps > 0)) return 0;
  const double count = std::ceil(duration_s * fps - 1e-6);
  if (count > kMaxFrames) {
    char what[64];
    std::snprintf(what, sizeof what, "%.2f s at %g fps", duration_s, fps);
    requireFrameLimit(count, what);
  }
  return static_cast<int>(count);
}

}  // namespace phonoscope::common
