// Traced keys in model space (SPEC 3; thesis 2.6): the mouth separated from global head
// movement by the reference points, then carried by a similarity transform into the face
// model's frontal plane (millimetres, x to the face's left, y up), where the fit compares
// it with the model's mouth. Image points have y down, so the map flips y first.
#pragma once

#include "face/mouth_model.h"
#include "fitting/keys.h"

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
  Similarity then(const Similarity& next) const;  // next after this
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
  NamedPoints points;
  std::optional<double> width_mm, height_mm;
};

struct ModelSpace {
  Mapping mapping = Mapping::kNeutral;
  std::optional<int> neutral_frame;  // the neutral key used (kNeutral)
  std::vector<ModelKey> keys;        // one per input key, in order
};

// Where a key point lies on the model: one of the model's named points, or a lip-patch
// sample (the right-side inner lower corner: the model names Brooke & Summerfield's points
// on the left only). "jaw" is the model's bs_1 (the chin, carried by the jaw).
struct ModelPoint {
  int index = -1;  // model point index, or -1 for a patch sample
  int patch = -1;
  double u = 0, v = 0;
};
std::optional<ModelPoint> modelPoint(const face::MouthModel& model, const std::string& key_point);

// The point's frontal (X, Y) from the model's posed control and named points.
template <class T>
Eigen::Matrix<T, 2, 1> frontalPoint(const face::MouthModel& model, const ModelPoint& where,
                                    const Eigen::Matrix<T, 3, 1>* control, const Eigen::Matrix<T, 3, 1>* points) {
  if (where.index >= 0) return points[where.index].template head<2>();
  return face::evaluatePatch<T>(model.rig().lips, control, where.patch, where.u, where.v).template head<2>();
}

// The model's rest mouth seen from the front, under the key point names (no aliases).
NamedPoints frontalRestPoints(const face::MouthModel& model);

// Carries validated keys into model space. Throws "origin: key N (frame F): problem" for
// a key the mapping cannot place (too few reference points shared with the neutral key,
// too few mouth points for the neutral's similarity) and "origin: problem" when no neutral
// key can be found or the requested one is absent.
ModelSpace toModelSpace(const KeySet& keys, const face::MouthModel& model, const ModelSpaceOptions& options,
                        const std::string& origin);

// The neutral key's index: options.neutral_frame's key, else the key with the smallest
// inner opening relative to its width (it must have corners and inner lips, or measures).
size_t findNeutralKey(const KeySet& keys, const ModelSpaceOptions& options, const std::string& origin);

}  // namespace phonoscope::fitting
