// Round trip: keys made from known tensions are fitted back (SPEC 4). Tensions are
// compared where the front view can tell them apart (see ObservableCombinations).
#include "fitting/fit.h"
#include "synthetic.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <Eigen/SVD>

#include <cmath>
#include <iostream>

namespace phonoscope::fitting {
namespace {

using synthetic::KeyOptions;
using synthetic::References;

const face::MouthModel& model() {
  static const face::MouthModel m(face::defaultRig());
  return m;
}

// d(frontal key points)/d(tensions) at a pose: rows x, y per point the model has.
Eigen::MatrixXd frontJacobian(const std::vector<double>& t) {
  using Jet = ceres::Jet<double, 8>;
  const auto& names = model().parameterNames();
  std::vector<Jet> params(names.size(), Jet(0.0));
  for (int i = 0; i < 8; ++i)
    params[std::find(names.begin(), names.end(), face::mouthParameters()[i]) - names.begin()] = Jet(t[i], i);
  std::vector<Eigen::Matrix<Jet, 3, 1>> control(model().controlCount()), points(model().pointNames().size());
  model().evaluate(params.data(), control.data(), points.data());
  std::vector<Eigen::RowVectorXd> rows;
  for (const std::string& name : keys::mouthPointNames()) {
    const int index = modelPointIndex(model(), name);
    if (index < 0) continue;
    const auto& p = points[index];
    rows.push_back(p.x().v.transpose());
    rows.push_back(p.y().v.transpose());
  }
  Eigen::MatrixXd j(rows.size(), 8);
  for (size_t r = 0; r < rows.size(); ++r) j.row(r) = rows[r];
  return j;
}

std::vector<double> fitted(const KeyFit& fit) { return synthetic::tensionVector(fit.tensions); }

TEST(RoundTrip, NoiseFreeKeysGiveBackEveryTension) {
  std::mt19937 rng(11);
  KeyOptions options;
  options.noise_px = 0;
  std::vector<face::Pose> poses;
  for (int i = 0; i < 12; ++i) poses.push_back(synthetic::randomPose(rng));
  keys::KeySet keys = synthetic::keySet(model(), poses, options, rng);
  FitOptions fit;
  fit.rest_weight = 1e-6;  // the prior's pull would bias the weakly seen combinations
  FitResult result = fitKeys(keys, model(), fit, "synthetic");
  ASSERT_EQ(result.mapping, Mapping::kLandmarks);
  for (size_t k = 0; k < poses.size(); ++k) {
    SCOPED_TRACE("key " + std::to_string(k));
    EXPECT_TRUE(result.keys[k].converged) << result.keys[k].problem;
    EXPECT_LT(result.keys[k].residual_mm, 0.01);
    auto truth = synthetic::tensionVector(poses[k]), got = fitted(result.keys[k]);
    for (int i = 0; i < 8; ++i) EXPECT_NEAR(got[i], truth[i], 0.01) << face::mouthParameters()[i];
  }
}

TEST(RoundTrip, NoisyKeysFitWithinOnePercentAndRecoverTheObservableTensions) {
  std::mt19937 rng(5);
  KeyOptions options;  // 0.5 px noise at 4 px/mm
  std::vector<face::Pose> poses;
  for (int i = 0; i < 40; ++i) poses.push_back(synthetic::randomPose(rng));
  keys::KeySet keys = synthetic::keySet(model(), poses, options, rng);
  FitResult result = fitKeys(keys, model(), FitOptions{}, "synthetic");
  std::vector<double> worstRaw(8, 0), worstSeen(8, 0);
  for (size_t k = 0; k < poses.size(); ++k) {
    SCOPED_TRACE("key " + std::to_string(k));
    const KeyFit& fit = result.keys[k];
    EXPECT_TRUE(fit.converged) << fit.problem;
    EXPECT_LT(fit.residual_pct, 1.0);
    auto truth = synthetic::tensionVector(poses[k]);
    Eigen::VectorXd error = Eigen::Map<const Eigen::VectorXd>(fitted(fit).data(), 8) -
                            Eigen::Map<const Eigen::VectorXd>(truth.data(), 8);
    // The error within the directions the front view sees well: those along which the
    // noise (0.5 px = 0.125 mm a coordinate) moves the fit by less than 0.05 / 3.
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(frontJacobian(truth), Eigen::ComputeFullV);
    const double noiseMm = options.noise_px / options.camera.pixels_per_mm;
    int well = 0;
    while (well < 8 && svd.singularValues()[well] >= 3 * noiseMm / 0.05) ++well;
    EXPECT_EQ(well, 5) << "the front view should see 5 of the 8 directions well";
    Eigen::MatrixXd seen = svd.matrixV().leftCols(well);
    Eigen::VectorXd observable = seen * (seen.transpose() * error);
    for (int i = 0; i < 8; ++i) {
      worstRaw[i] = std::max(worstRaw[i], std::abs(error[i]));
      worstSeen[i] = std::max(worstSeen[i], std::abs(observable[i]));
    }
    EXPECT_LT(std::abs(error[0]), 0.05) << "jaw";
    EXPECT_LT(std::abs(error[1]), 0.05) << "orbicularis_oris";
    for (int i = 2; i < 8; ++i) EXPECT_LT(std::abs(observable[i]), 0.05) << face::mouthParameters()[i];
  }
  std::cout << "worst error (raw / observable part) over " << poses.size() << " keys:\n";
  for (int i = 0; i < 8; ++i)
    std::cout << "  " << face::mouthParameters()[i] << " " << worstRaw[i] << " / " << worstSeen[i] << "\n";
  std::cout << "median residual " << result.summary.median_residual_pct << " %, worst "
            << result.summary.worst_residual_pct << " %\n";
}

// What the front view cannot tell apart, at a typical speaking pose: three directions of
// the eight are seen far less well than the rest (ambiguous under 0.5 px noise).
//  - On each side, zygomatic major + angular depressor against risorius. Three muscles
//    pull one corner, which the front view sees move in two dimensions: the up-and-out
//    and down-and-out pulls, their vertical parts cancelling, add up to risorius' outward
//    pull. Only the way each muscle's zone spreads over the neighbouring lip points tells
//    them apart (a fraction of a millimetre). Depth would not help: the three pull
//    directions lie nearly in one plane, along the cheek. Left and right give a symmetric
//    and an antisymmetric direction.
//  - Risorius co-contracting with orbicularis oris: the corners pulled out and in at once.
TEST(RoundTrip, TheFrontViewConfusesTheCornerMuscles) {
  std::vector<double> t = {0.3, 0.2, 0.2, 0.2, 0.15, 0.15, 0.2, 0.2};
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(frontJacobian(t), Eigen::ComputeFullV);
  const Eigen::VectorXd& sv = svd.singularValues();
  std::cout << "frontal singular values (mm per unit tension):";
  for (int i = 0; i < 8; ++i) std::cout << " " << sv[i];
  std::cout << "\n";
  EXPECT_LT(sv[5], 0.25 * sv[4]);
  for (int k = 5; k < 8; ++k) {
    Eigen::VectorXd v = svd.matrixV().col(k);
    SCOPED_TRACE("weak direction " + std::to_string(k));
    EXPECT_LT(std::abs(v[0]), 0.05) << "jaw takes no part";
    std::cout << "direction " << k << ":";
    for (int i = 0; i < 8; ++i) std::cout << " " << face::mouthParameters()[i] << " " << v[i];
    std::cout << "\n";
  }
  for (int k = 6; k < 8; ++k) {
    Eigen::VectorXd v = svd.matrixV().col(k);
    for (int side = 0; side < 2; ++side) {  // zygomatic, depressor, risorius of one side
      double zyg = v[2 + side], dep = v[4 + side], ris = v[6 + side];
      EXPECT_GT(zyg * dep, 0) << "zygomatic and depressor pull together";
      EXPECT_LT(zyg * ris, 0) << "against risorius";
    }
  }
  Eigen::VectorXd coContraction = svd.matrixV().col(5);
  EXPECT_GT(coContraction[6] * coContraction[1], 0) << "risorius with orbicularis";
  EXPECT_GT(coContraction[7] * coContraction[1], 0) << "risorius with orbicularis";
}

}  // namespace
}  // namespace phonoscope::fitting
