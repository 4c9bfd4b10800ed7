// Fitting muscle tensions to traced mouth keys (SPEC 4; thesis Investigation 4, 5.9): each
// key becomes the tensions of the mouth set (jaw, orbicularis oris, zygomatic major,
// angular depressor, risorius; left and right) whose modelled frontal mouth matches it.
// Lip protrusion is not fitted: the model derives it from the mouth width (5.9).
//
// Per key, Ceres minimises over tensions t in [0, 1]
//   (sum_points huber(|P_model(t) - P_key|^2) + sum_measures error^2
//    + (opening_weight * opening error)^2) / observations
//   + rest_weight |t|^2 + smooth_weight sum_neighbours |t - t_neighbour|^2
// with exact derivatives (automatic differentiation through face::MouthModel), warm
// started from the previous key.
#pragma once

#include "face/mouth_model.h"
#include "face/pose.h"
#include "keys/keys.h"
#include "fitting/model_space.h"

#include <nlohmann/json_fwd.hpp>

#include <optional>
#include <string>
#include <vector>

namespace phonoscope::fitting {

struct FitOptions {
  ModelSpaceOptions space;
  double loss_scale_mm = 1.5;   // Huber loss: point errors beyond this count linearly
  double rest_weight = 0.002;   // prior toward rest, in mm^2 of mean squared error per unit
                                // tension^2 (settles what the front view cannot tell apart)
  double opening_weight = 3;    // the inner-lip opening's error counts this many times over
                                // (on top of its points; 0: points only)
  double smooth_weight = 0;     // W: the cost of a unit tension change between neighbouring
                                // keys, in the same units; > 0: all keys are solved together,
                                // starting from the independent fits
  int max_iterations = 50;      // Levenberg-Marquardt iterations per key
  int min_points = 3;           // a key needs this many mouth points, or a width or height
};

struct KeyFit {
  int frame = 0;
  double time_s = 0;
  face::Pose tensions;        // the fitted mouth parameters (those the rig has)
  double residual_mm = 0;     // RMS over the key's points (distance) and measures (error)
  double residual_pct = 0;    // residual_mm as % of the model's rest mouth width
  bool converged = false;
  int iterations = 0;
  std::string problem;        // why it did not converge (empty when it did)
};

struct FitSummary {
  double median_residual_pct = 0, worst_residual_pct = 0;
  int worst_frame = -1;
  int unconverged = 0;        // keys that did not converge (reported in keys, never dropped)
  double mean_iterations = 0;
};

struct FitResult {
  Mapping mapping = Mapping::kNeutral;
  std::optional<int> neutral_frame;
  std::vector<KeyFit> keys;   // one per input key, in order
  FitSummary summary;
};

// Fits every key. Throws "origin: key N (frame F): problem" for a key with too few points
// (FitOptions::min_points) and any error of validateKeys / toModelSpace.
FitResult fitKeys(const keys::KeySet& keys, const face::MouthModel& model, const FitOptions& options,
                  const std::string& origin);

// One key in model space on its own (no smoothing), warm started from `start`
// (face::mouthParameters() order; empty: rest).
KeyFit fitKey(const ModelKey& key, const face::MouthModel& model, const FitOptions& options,
              const std::vector<double>& start = {});

FitSummary summarise(const std::vector<KeyFit>& keys);

// The fit file (format "phonoscope-fit", version 1; README "fit"): {"keys":[{"frame",
// "time_s","tensions":{..},"residual_mm","residual_pct","converged","iterations"
// [,"problem"]}],"summary":{..},"mapping":..[,"neutral_frame"]}. speechmap reads it.
nlohmann::ordered_json fitToJson(const FitResult& result);
std::string fitJsonText(const FitResult& result);  // one key per line

}  // namespace phonoscope::fitting
