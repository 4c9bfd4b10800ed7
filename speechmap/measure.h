// A sync's mouth over time: its tension tracks measured through the face model (SPEC 2.8),
// the width and inner opening of every frame. What the comparison scores (compare/) and
// the audio-visual offset of fitted keys correlates.
#pragma once

#include "face/mouth_model.h"
#include "speechmap/tracks.h"

#include <vector>

namespace phonoscope::speechmap {

// A mouth over time, one value per frame at `fps`, in millimetres.
struct MouthSeries {
  double fps = 25;
  std::vector<double> width_mm, opening_mm;
};

MouthSeries measureTracks(const FrameTracks& tracks, const face::MouthModel& model);

}  // namespace phonoscope::speechmap
