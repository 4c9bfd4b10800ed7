// Phonetic keys (SPEC 6, thesis Investigation 1): phoneme timings -> viseme classes ->
// preset tensions keyed at the phones' frames, with the animators' rules, or blended with
// Cohen & Massaro's dominance functions (coarticulation) instead of plain keys.
#pragma once

#include "speechmap/exposure.h"
#include "speechmap/phonemes.h"
#include "speechmap/timeline.h"
#include "speechmap/visemes.h"

#include <string>
#include <vector>

namespace phonoscope::speechmap {

struct PhoneticOptions {
  double lead_frames = 1.0;     // mouth shapes anticipate the sound by this many frames
  int min_closed_frames = 2;    // a closed mouth (/m b p/) is held at least this many frames
  double articulation = 1.0;    // presets scaled toward rest by this (plain keys over-articulate)
  double min_pause_s = 0.12;    // a gap between phones this long returns the mouth to rest
  Ease ease = Ease::EaseInOut;  // interpolation between plain keys
  bool coarticulation = false;  // dominance blend on every frame instead of plain keys
  double anticipation_per_s = 12.0;  // dominance decay rate before a segment's centre (theta)
  double carryover_per_s = 18.0;     // ... and after it
  std::vector<double> emphasis;      // per phone, its shape's scale on top of articulation (1: the
                                     // preset; emphasisOf); empty: every phone 1
};

// The options a table's timing asks for at `fps` (lead in frames, holds, articulation,
// coarticulation and its rates).
PhoneticOptions timedOptions(const VisemeTiming& timing, double fps);

// Each phone's emphasis from the sound (VisemeTiming's loudness and duration gains): vowels
// by their loudest frame of `opening` (the sound's opening estimate, one value a frame at
// `fps`) and their duration against the dialogue's medians; other phones 1.
std::vector<double> emphasisOf(const std::vector<PhoneInterval>& phones, const VisemeTable& table,
                               const std::vector<double>& opening, double fps);

// Whether an ARPAbet phone (stress digits allowed) is a vowel.
bool isVowelPhone(const std::string& phone);

// Tension tracks for the table's parameters over frames 0..frame_count-1 at `fps`.
// Plain keys: one key per phone at its centre (a closed phone: from its start, held at
// least min_closed_frames), rest keys in pauses and before/after speech; where keys fall on
// one frame a closed phone wins, then the longer phone. Coarticulation: per frame,
// F(t) = sum_s D_s(t) T_s / sum_s D_s(t), D_s(t) = alpha_s exp(-theta |t - centre_s|),
// with the closed holds kept. Throws std::runtime_error for a phone the table lacks.
TrackSet phoneticTracks(const std::vector<PhoneInterval>& phones, const VisemeTable& table,
                        double fps, int frame_count, const PhoneticOptions& options = {});

// The viseme class sounding at each frame's middle (rest between and around the phones).
std::vector<std::string> frameVisemes(const std::vector<PhoneInterval>& phones, const VisemeTable& table,
                                      double fps, int frame_count);

// The exposure sheet of the phones: each phone and word at the frame where its sound
// starts, the viseme sounding at each frame's middle, key marks where `keys` has keys.
ExposureSheet phoneticExposureSheet(const std::vector<PhoneInterval>& phones,
                                    const VisemeTable& table, double fps, int frame_count,
                                    const TrackSet& keys);

}  // namespace phonoscope::speechmap
