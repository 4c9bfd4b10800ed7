// Muscle-fitted keys (SPEC 6, thesis Investigation 4): the tensions the fit found for the
// traced frames become tension keys at those frames, interpolated per parameter; and the
// audio-visual offset between the video's mouth opening and the sound's.
#pragma once

#include "speechmap/timeline.h"

#include <map>
#include <string>
#include <vector>

namespace phonoscope::speechmap {

struct FittedKey {
  int frame = 0;        // video frame of the traced key
  double time_s = 0.0;
  std::map<std::string, double> tensions;
  double residual_mm = 0.0;
  bool converged = true;
};

// The fit's output: {"keys":[{"frame":..,"time_s":..,"tensions":{"jaw":..,..},
// "residual_mm":..,"converged":true},..]}. Keys must be in frame order with finite tensions
// in 0..1; throws std::runtime_error "name: keys[i]: problem".
std::vector<FittedKey> parseFittedKeys(const std::string& json_text, const std::string& name);
std::vector<FittedKey> readFittedKeys(const std::string& path);

// The frame rate the keys were traced at, from frame / time_s (0 when no key tells).
double fittedKeysFps(const std::vector<FittedKey>& keys);

// A key per fitted frame for every parameter, moved by shift_frames (keys pushed before
// frame 0 are dropped), with `ease` between keys.
TrackSet fittedTracks(const std::vector<FittedKey>& keys, int shift_frames = 0,
                      Ease ease = Ease::EaseInOut);

// The lag, in frames within +-max_lag_frames, that maximises the Pearson correlation of
// the video opening's frame-to-frame change at f + lag with the audio opening's at f, over
// the frames both cover: lag > 0 when the video's mouth moves later than the sound.
// Shifting the video keys by -lag_frames corrects it.
struct AvOffset {
  int lag_frames = 0;
  double correlation = 0.0;  // of the changes, at that lag
};
AvOffset estimateAvOffset(const std::vector<double>& video_opening,
                          const std::vector<double>& audio_opening, int max_lag_frames);

// The audio-only path: the jaw follows the sound's per-frame opening (0..1), led by
// lead_frames, up to jaw_open (the open viseme's jaw) times articulation.
struct AudioJawOptions {
  double jaw_open = 0.35;
  double articulation = 1.0;
  double lead_frames = 1.0;
};
std::vector<double> audioJaw(const std::vector<double>& opening, const AudioJawOptions& options = {});

}  // namespace phonoscope::speechmap
