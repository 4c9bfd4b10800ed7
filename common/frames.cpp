#include "common/frames.h"

#include <cmath>

namespace phonoscope::common {

int frameAt(double time_s, double fps) { return static_cast<int>(std::floor(time_s * fps + 1e-9)); }

int frameCount(double duration_s, double fps) {
  if (!(duration_s > 0) || !(fps > 0)) return 0;
  return static_cast<int>(std::ceil(duration_s * fps - 1e-6));
}

}  // namespace phonoscope::common
