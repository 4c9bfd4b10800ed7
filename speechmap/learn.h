// Mouth shapes learned from footage (`phonoscope learn`): a viseme table whose shapes,
// timing and emphasis come from what real mouths did, not from a hand-made table.
//
// Each clip gives the actor's mouth on every frame (the trace fitted to the muscles,
// fitting/), the phones (the transcript aligned, or given) and the sound's opening
// estimate (audio/). From them:
//  - every viseme class's target tensions: the median, over the class's phones, of the
//    fitted tensions at each phone's telling frame (a vowel's most open, a closure's least
//    open, any other phone's middle); "rest" from the frames of silence; classes seen fewer
//    than `min_occurrences` times, and tensions the front view cannot see (the lower lip's
//    tuck), keep the base table's;
//  - the vowels' emphasis from the sound (VisemeTiming's gains): least squares of each
//    vowel's fitted opening over its target's against its loudness and duration;
//  - the lead and the blending (plain keys, or dominance blending at a few rates): those
//    that make the phonetic sync's opening follow the fitted mouth's best (mean Pearson r
//    over the clips);
//  - the articulation: the scale that makes the sync move as much as the mouth did (mean
//    over-articulation, total variation over the mouth's, 1).
#pragma once

#include "face/mouth_model.h"
#include "speechmap/phonemes.h"
#include "speechmap/tracks.h"
#include "speechmap/visemes.h"

#include <string>
#include <vector>

namespace phonoscope::speechmap {

struct LearningClip {
  std::string name;
  FrameTracks mouth;                  // the fitted mouth, one value a frame
  std::vector<PhoneInterval> phones;  // what was said, timed
  std::vector<double> sound_opening;  // the sound's opening estimate at mouth.fps (may be empty)
};

struct LearnOptions {
  int min_occurrences = 2;                                        // phones a class needs to be learned
  double prior_weight = 3;  // a class's target: (n median + k base) / (n + k) of its n samples
  std::vector<double> leads_s{-0.04, -0.02, 0, 0.02, 0.04, 0.06};  // lead times tried
};

// How a table's sync follows one clip's mouth.
struct LearningScore {
  double opening_r = 0;          // Pearson r of the sync's opening and the mouth's, lag 0
  double over_articulation = 0;  // total variation of the sync's opening over the mouth's
};

// The table learned from `clips` on top of `base` (its phones, Rhubarb map and untaught
// classes). Throws std::invalid_argument for no clips, or clips without phones.
VisemeTable learnVisemeTable(const std::vector<LearningClip>& clips, const VisemeTable& base,
                             const face::MouthModel& model, const LearnOptions& options = {});

// The phonetic sync of `clip`'s phones with `table` (its timing and emphasis) against its mouth.
LearningScore scoreTable(const LearningClip& clip, const VisemeTable& table, const face::MouthModel& model);

}  // namespace phonoscope::speechmap
