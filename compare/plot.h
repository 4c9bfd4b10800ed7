// The comparison plot (SPEC 7, like thesis Fig. 36c): the mouth opening of the reference
// and of each sync over the frames, with the sound's accents marked.
#pragma once

#include "compare/compare.h"

#include <string>
#include <vector>

namespace phonoscope::compare {

// Writes a 1000 x 360 PNG: the reference's opening in black, each candidate's in a colour
// of its own, named at the top; accent frames as orange verticals.
void writeOpeningPlot(const std::string& png_path, const MouthSeries& reference,
                      const std::vector<MouthSeries>& candidates, const std::vector<std::string>& names,
                      const std::vector<int>& accent_frames);

}  // namespace phonoscope::compare
