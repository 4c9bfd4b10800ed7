// Synthetic traced keys for the fit's tests and benchmark: the model posed with known
// tensions, seen by a frontal camera, with Gaussian pixel noise and optional head motion.
#pragma once

#include "face/measurements.h"
#include "keys/keys.h"
#include "fitting/model_space.h"

#include <random>
#include <string>
#include <vector>

namespace phonoscope::fitting::synthetic {

enum class References {
  kLandmarks,  // ref_<landmark> (as `phonoscope pose --keys-out` writes them)
  kAnonymous,  // ref_0, ref_1, ...: the fit must find a neutral key
  kNone,
};

struct KeyOptions {
  face::Camera camera;       // frontal, 4 px/mm by default
  double noise_px = 0.5;     // standard deviation of the Gaussian noise on every coordinate
  References references = References::kLandmarks;
  Similarity head;           // head motion in the image (applied to every point)
  std::vector<std::string> points;  // key point names to write; empty: every one the model has
};

// The key of `pose` at `frame` (time frame / fps).
keys::MouthKey key(const face::MouthModel& model, const face::Pose& pose, int frame, double fps,
             const KeyOptions& options, std::mt19937& rng);

// A keys file of one key per pose, frames 0, step, 2 step...
keys::KeySet keySet(const face::MouthModel& model, const std::vector<face::Pose>& poses, const KeyOptions& options,
              std::mt19937& rng, int step = 5, double fps = 25);

// Random mouth tensions: jaw in [0, 0.7], the other mouth parameters in [0, 0.6].
face::Pose randomPose(std::mt19937& rng);

// The mouth parameters of a pose in face::mouthParameters() order (absent: 0).
std::vector<double> tensionVector(const face::Pose& pose);

}  // namespace phonoscope::fitting::synthetic
