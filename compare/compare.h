// Comparing syncs (SPEC 7): a candidate mouth (a sync's tracks measured through the face
// model) against a reference (the actor's traced mouth on every frame), as the numbers a
// researcher reports: per-frame width and opening error in % of the rest width, Pearson
// correlation of the opening, bilabial closure hits, the best lag, and over-articulation.
#pragma once

#include "speechmap/measure.h"

#include <string>
#include <vector>

namespace phonoscope::compare {

using speechmap::MouthSeries;

struct CompareOptions {
  double rest_width_mm = 50;  // errors are given in % of this
  int max_lag_frames = 5;     // the lag search runs over -max..+max
  double sealed_mm = 0.5;     // a closure is hit when the candidate's lips are sealed: an inner
                              // opening of at most this (speechmap::kSealedMm) ...
  int closure_tolerance = 1;  // ... within this many frames of the bilabial's middle
};

// The errors and the correlation over a subset of the frames (those that were not a
// fitted sync's keys: there the sync shows the reference's own points).
struct SubsetScore {
  double width_error_pct = 0, opening_error_pct = 0, opening_r = 0;
  int frames = 0;
};

struct SyncScore {
  double width_error_pct = 0;    // mean |candidate - reference| width, % of rest width
  double opening_error_pct = 0;  // likewise for the opening height
  double opening_r = 0;          // Pearson r of the openings over the common frames
  double closure_hit_rate = 0;   // share of bilabials at which the candidate's lips are sealed
  int closures = 0;              // bilabials scored
  int best_lag_frames = 0;       // shift of the candidate that best matches the reference
                                 // (positive: the candidate lags behind)
  double best_lag_r = 0;         // the correlation at that lag
  double over_articulation = 0;  // total variation of the candidate's opening / reference's
  int frames = 0;                // frames compared
  SubsetScore between_keys;      // over the frames that were not the candidate's keys (all
                                 // frames when it has none)
};

// Scores `candidate` against `reference` over their common frames (the shorter length).
// bilabial_frames: frames of /m b p/ (from the phoneme timings); empty leaves the hit rate
// 0. key_frames: the candidate's keys, left out of `between_keys`. Throws
// std::invalid_argument when the frame rates differ or there are fewer than 3 frames.
SyncScore compareSync(const MouthSeries& candidate, const MouthSeries& reference,
                      const std::vector<int>& bilabial_frames, const CompareOptions& options = {},
                      const std::vector<int>& key_frames = {});

}  // namespace phonoscope::compare
