// How the fit uses what it is given: partial point sets, outlying points (robust loss),
// the previous key (warm start), neighbouring keys (smoothing) and the rest prior.
#include "fitting/fit.h"
#include "synthetic.h"

#include <gtest/gtest.h>

#include <cmath>

namespace phonoscope::fitting {
namespace {

const face::MouthModel& model() {
  static const face::MouthModel m(face::defaultRig());
  return m;
}

const face::Pose kSpeaking = {{"jaw", 0.35}, {"orbicularis_oris", 0.3}, {"zygomatic_major_l", 0.2},
                              {"zygomatic_major_r", 0.15}, {"depressor_anguli_r", 0.1}};

double tension(const KeyFit& fit, const char* name) { return fit.tensions.at(name); }

keys::KeySet keysWith(const std::vector<std::string>& points, std::mt19937& rng) {
  synthetic::KeyOptions options;
  options.points = points;
  return synthetic::keySet(model(), {kSpeaking}, options, rng);
}

TEST(FitBehaviour, PartialPointSetsStillGiveJawAndOrbicularis) {
  std::mt19937 rng(20);
  std::vector<std::string> outer, inner;
  for (int i = 0; i < 12; ++i) outer.push_back("outer_" + std::to_string(i));
  for (int i = 0; i < 8; ++i) inner.push_back("inner_" + std::to_string(i));
  // Brooke & Summerfield's right-side set (keyFromBrookeSummerfield's names).
  std::vector<std::string> brooke;
  for (int n = 1; n <= 12; ++n) brooke.push_back(keys::brookeSummerfieldPointName(n, keys::Side::kRight));
  for (const auto& [label, points] : {std::pair{"outer lip", outer}, std::pair{"inner lip", inner},
                                      std::pair{"Brooke & Summerfield", brooke}}) {
    SCOPED_TRACE(label);
    FitResult fit = fitKeys(keysWith(points, rng), model(), FitOptions{}, "keys");
    EXPECT_TRUE(fit.keys[0].converged);
    EXPECT_LT(fit.keys[0].residual_pct, 1.0);
    EXPECT_NEAR(tension(fit.keys[0], "jaw"), 0.35, 0.05);
    EXPECT_NEAR(tension(fit.keys[0], "orbicularis_oris"), 0.3, 0.05);
  }
}

TEST(FitBehaviour, AnOutlyingPointIsDiscountedByTheRobustLoss) {
  std::mt19937 rng(21);
  keys::KeySet keys = keysWith({}, rng);
  keys.keys[0].points["outer_9"].y() += 40;  // a tracking failure: 10 mm off
  keys.keys[0].points.erase("lower_outer_mid");
  keys::deriveAliases(keys.keys[0]);
  FitOptions robust, squared;
  squared.loss_scale_mm = 1e6;  // Huber with a scale this large is plain least squares
  const double robustError = std::abs(tension(fitKeys(keys, model(), robust, "keys").keys[0], "jaw") - 0.35);
  const double squaredError = std::abs(tension(fitKeys(keys, model(), squared, "keys").keys[0], "jaw") - 0.35);
  EXPECT_LT(robustError, 0.05);
  EXPECT_GT(squaredError, 2 * robustError);
}

// A slowly moving mouth: each key a small step from the last.
std::vector<face::Pose> slowSequence(int n) {
  std::vector<face::Pose> poses;
  for (int k = 0; k < n; ++k) {
    double phase = 0.3 * k;
    poses.push_back({{"jaw", 0.3 + 0.2 * std::sin(phase)}, {"orbicularis_oris", 0.3 + 0.1 * std::cos(phase)},
                     {"zygomatic_major_l", 0.2}, {"zygomatic_major_r", 0.2}});
  }
  return poses;
}

// Starting from the previous key's tensions must not lead the solver elsewhere than a
// start from rest does, nor cost it much more.
TEST(FitBehaviour, WarmStartFromThePreviousKeyFindsTheColdStartsMinimum) {
  std::mt19937 rng(22);
  keys::KeySet keys = synthetic::keySet(model(), slowSequence(20), synthetic::KeyOptions{}, rng);
  FitResult warm = fitKeys(keys, model(), FitOptions{}, "keys");
  ModelSpace space = toModelSpace(keys, model(), {}, "keys");
  std::vector<KeyFit> cold;
  for (const ModelKey& key : space.keys) cold.push_back(fitKey(key, model(), FitOptions{}));
  EXPECT_LE(warm.summary.mean_iterations, 1.2 * summarise(cold).mean_iterations);
  for (size_t k = 0; k < cold.size(); ++k)
    EXPECT_NEAR(tension(warm.keys[k], "jaw"), tension(cold[k], "jaw"), 1e-3) << "the same minimum";
}

TEST(FitBehaviour, SmoothingPullsNeighbouringKeysTogether) {
  std::mt19937 rng(23);
  synthetic::KeyOptions options;
  options.noise_px = 2.0;  // noisy keys of a mouth that does not move
  keys::KeySet keys = synthetic::keySet(model(), std::vector<face::Pose>(15, kSpeaking), options, rng);
  auto jitter = [](const FitResult& r, const char* name) {  // total variation over the keys
    double sum = 0;
    for (size_t k = 1; k < r.keys.size(); ++k) sum += std::abs(r.keys[k].tensions.at(name) - r.keys[k - 1].tensions.at(name));
    return sum;
  };
  FitOptions smooth;
  smooth.smooth_weight = 10;
  FitResult plain = fitKeys(keys, model(), FitOptions{}, "keys"), smoothed = fitKeys(keys, model(), smooth, "keys");
  EXPECT_EQ(smoothed.summary.unconverged, 0);
  for (const char* name : {"zygomatic_major_l", "risorius_l", "depressor_anguli_r"})
    EXPECT_LT(jitter(smoothed, name), 0.5 * jitter(plain, name)) << name;
  EXPECT_NEAR(tension(smoothed.keys[7], "jaw"), 0.35, 0.05);
}

TEST(FitBehaviour, BareMeasuresLeaveTheRestAtRest) {
  // Width and height alone fix two things; the prior keeps the corner muscles that would
  // only trade off against each other at rest.
  keys::KeySet keys;
  keys.units = "mm";
  keys.keys = {keys::keyFromMeasures(0, 0, 50, 12)};
  FitResult fit = fitKeys(keys, model(), FitOptions{}, "keys");
  EXPECT_GT(tension(fit.keys[0], "jaw"), 0.2);
  for (const char* name : {"zygomatic_major_l", "depressor_anguli_r", "risorius_l"})
    EXPECT_LT(tension(fit.keys[0], name), 0.02) << name;
}

}  // namespace
}  // namespace phonoscope::fitting
