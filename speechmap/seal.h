// Sealed lips, the animator's first rule: the lips meet on m, b and p. Every sync
// (phonetic, fitted, recognised) is sealed at its bilabials: within a frame of the middle
// of each /m b p/ the inner opening is at most kSealedMm (SPEC 7). A traced mouth never
// quite closes (the tracker's inner lips stay a few pixels apart), so a fitted sync's
// closures are found relative to the speaker's own closed level in the trace, with no
// transcript needed, and snapped shut; phones, when known, confirm them.
#pragma once

#include "face/mouth_model.h"
#include "speechmap/phonemes.h"
#include "speechmap/tracks.h"

#include <vector>

namespace phonoscope::speechmap {

inline constexpr double kSealedMm = 0.5;

// Whether a phone label is /m b p/ (ARPAbet M, B, P; Rhubarb's closed shape A).
bool isBilabial(const std::string& phone);
// The frame at the middle of every /m b p/ phone (frames from 0 at `fps`).
std::vector<int> bilabialFrames(const std::vector<PhoneInterval>& phones, double fps);

// The closures of a mouth seen on some frames (`frames` ascending, `opening_mm` theirs):
// its dips (a frame no more open than either neighbour, less than one) that come within
// max(margin_mm, a quarter of the opening's range) of the speaker's closed level, the
// least open dip. A traced closure's residual opening thus counts as closed.
std::vector<int> closuresOf(const std::vector<int>& frames, const std::vector<double>& opening_mm,
                            double margin_mm = 1.0);

// The pose nearest `pose` whose mouth is sealed: the jaw brought up as far as needed
// (bisection on its tension), then, if that is not enough, every other mouth tension
// eased toward rest the same way. The pose itself when it is already sealed.
face::Pose sealedPose(const face::Pose& pose, const face::MouthModel& model);

// Seals `tracks` at each frame in `frames` (ignoring those outside), unless a frame within
// `tolerance` of it is sealed already.
void sealLips(FrameTracks& tracks, const std::vector<int>& frames, const face::MouthModel& model, int tolerance = 1);

}  // namespace phonoscope::speechmap
