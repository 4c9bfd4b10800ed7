// Traced keys in model space (SPEC 3; thesis 2.6): the mouth separated from global head
// movement by the reference points, then carried by a similarity transform into the face
// model's frontal plane (millimetres, x to the face's left, y up), where the fit compares
// it with the model's mouth. Image points have y down, so the map flips y first.
#pragma once

#include "face/measurements.h"
#include "face/mouth_model.h"
#include "keys/keys.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace phonoscope::fitting {

// p -> scale * R(angle) * p + offset, in the plane (no reflection).
struct Similarity {
  double scale = 1, angle_rad = 0;
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
  Eigen::Vector2d apply(const Eigen::Vector2d& p) const;
};

// Least-squares similarity carrying `from` onto `to` (Umeyama, closed form in the complex
// plane), weighted; needs two distinct points of nonzero total weight (throws otherwise).
Similarity fitSimilarity(const std::vector<Eigen::Vector2d>& from, const std::vector<Eigen::Vector2d>& to,
                         const std::vector<double>& weights = {});

// The same, robust: reweighted twice with Cauchy weights (scale 2.2 x the median residual),
// so a few moving points (eyelids in a blink, nostrils in a smile) do not pull it.
Similarity fitSimilarityRobust(const std::vector<Eigen::Vector2d>& from,
                               const std::vector<Eigen::Vector2d>& to);

struct ModelSpaceOptions {
  std::optional<int> neutral_frame;   // the neutral (closed, rest) key; empty: found automatically
  double closed_opening = 0.03;       // an inner opening up to this fraction of the width (or lips
                                      // overlapping) counts as closed
  double max_neutral_opening = 0.15;  // the automatic neutral's inner opening may be at most this
                                      // fraction of its width
  bool relative_to_neutral = true;    // mouth points become the model's rest mouth plus their
                                      // displacement from the neutral key (the actor's own lip
                                      // shape cancels); false: the mapped points themselves
};

// How the keys were carried into model space.
enum class Mapping {
  kLandmarks,  // each key's reference points are named after rig landmarks (ref_nose_tip...):
               // one similarity per key onto the landmarks' frontal positions; no neutral key
  kNeutral,    // head motion removed onto the neutral key's reference points (when there are
               // any), then the neutral mouth carried onto the model's rest mouth
  kMeasures,   // bare measures in mm: used as they are
};

// A key in model space: mouth points (canonical names, no aliases; frontal X, Y in mm) and
// measures in mm.
struct ModelKey {
  int frame = 0;
  double time_s = 0;
  keys::NamedPoints points;
  std::optional<double> width_mm, height_mm;
};

struct ModelSpace {
  Mapping mapping = Mapping::kNeutral;
  std::optional<int> neutral_frame;  // the neutral key used (kNeutral)
  std::vector<ModelKey> keys;        // one per input key, in order
};

// The model point index of a key point name (the model names its points as the keys
// format does); -1 for an alias (it repeats a canonical point) or a name the model lacks.
int modelPointIndex(const face::MouthModel& model, const std::string& key_point);

// The model's rest mouth seen from the front, under the key point names (no aliases).
keys::NamedPoints frontalRestPoints(const face::MouthModel& model);

// Carries validated keys into model space. Throws "origin: key N (frame F): problem" for
// a key the mapping cannot place (too few reference points shared with the neutral key,
// too few mouth points for the neutral's similarity) and "origin: problem" when no neutral
// key can be found or the requested one is absent.
ModelSpace toModelSpace(const keys::KeySet& keys, const face::MouthModel& model, const ModelSpaceOptions& options,
                        const std::string& origin);

// The neutral key's index: options.neutral_frame's key, else the first closed key (see
// closed_opening), else the key with the smallest inner opening relative to its width, if
// within max_neutral_opening (keys need the corners and inner lips, or measures, to count). A pursed or pressed mouth is closed
// too, so a sequence should start at rest, as speech clips do, or name its neutral key.
size_t findNeutralKey(const keys::KeySet& keys, const ModelSpaceOptions& options, const std::string& origin);

// The other way: the model's own mouth as a traced key would show it. The mouth points of
// `mouth` (face::measureMouth) projected by `camera`, with the rig's fixed landmarks as
// reference points (ref_nose_tip, ref_nose_base, ref_nasion, ref_eye_l, ref_eye_r), so that
// toModelSpace places the key directly. Frame and time are left to the caller.
keys::MouthKey modelMouthKey(const face::Rig& rig, const face::MouthMeasures& mouth, const face::Camera& camera);

}  // namespace phonoscope::fitting
