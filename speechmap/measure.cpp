#include "speechmap/measure.h"

#include "face/measurements.h"

namespace phonoscope::speechmap {

MouthSeries measureTracks(const FrameTracks& tracks, const face::MouthModel& model) {
  MouthSeries s;
  s.fps = tracks.fps;
  for (int f = 0; f < tracks.frame_count; ++f) {
    const face::MouthMeasures m = face::measureMouth(model, snapshot(tracks, f));
    s.width_mm.push_back(m.width_mm);
    s.opening_mm.push_back(m.height_mm);
  }
  return s;
}

}  // namespace phonoscope::speechmap
