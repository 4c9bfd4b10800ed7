// ARKit weights and Oculus visemes solved from the muscle model: the basis is the model's
// own mouth, plain poses give their own shape, the weights reproduce the model's mouth on a
// synthetic sync within the stated error, the visemes follow mouth and hint; the bounded
// least squares beneath meets its optimality conditions.
#include "exporters/blendshapes.h"
#include "exporters/detail/bounded_least_squares.h"
#include "face/rig.h"
#include "speechmap/speechmap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace phonoscope::exporters {
namespace {

double weightOf(const ArkitFrame& f, const std::string& name) {
  const auto& names = arkitNames();
  return f.weights[std::find(names.begin(), names.end(), name) - names.begin()];
}

// The mouth points of a pose as face::measureMouth gives them, in the solver's order.
std::vector<face::Vec3> measured(const face::MouthModel& model, const face::Pose& pose) {
  const face::MouthMeasures m = face::measureMouth(model, pose);
  std::vector<face::Vec3> out;
  for (const std::string& name : ArkitSolver::mouthPointNames()) out.push_back(m.points.at(name));
  return out;
}

double rms(const std::vector<face::Vec3>& a, const std::vector<face::Vec3>& b) {
  double sum = 0;
  for (std::size_t k = 0; k < a.size(); ++k) sum += (a[k] - b[k]).squaredNorm();
  return std::sqrt(sum / double(a.size()));
}

class Arkit : public ::testing::Test {
 protected:
  face::MouthModel model{face::defaultRig()};
  ArkitSolver solver{model};
};

TEST_F(Arkit, TheNamesAreArkitsFiftyTwo) {
  ASSERT_EQ(arkitNames().size(), 52u);
  for (const char* name : {"jawOpen", "mouthClose", "mouthFunnel", "mouthPucker", "mouthSmileLeft", "mouthStretchLeft",
                           "mouthRollLower", "mouthPressLeft", "mouthLowerDownLeft", "mouthUpperUpLeft", "tongueOut"})
    EXPECT_NE(std::find(arkitNames().begin(), arkitNames().end(), name), arkitNames().end()) << name;
}

TEST_F(Arkit, TheBasisIsTheModelsOwnMouth) {
  const std::vector<face::Vec3> rest = measured(model, {});
  int fromPoses = 0;
  for (const ArkitShape& shape : solver.basis()) {
    if (shape.pose.empty()) continue;
    const std::vector<face::Vec3> at = measured(model, shape.pose), base = measured(model, shape.base);
    for (std::size_t k = 0; k < at.size(); ++k)
      EXPECT_LT((shape.displacement_mm[k] - (at[k] - base[k])).norm(), 1e-9) << shape.name << " point " << k;
    ++fromPoses;
  }
  EXPECT_EQ(fromPoses, 15);  // all but mouthClose and mouthRollUpper (mouthRollLower is the tuck)
  EXPECT_EQ(solver.basis().front().pose, (face::Pose{{"jaw", 1.0}}));
}

TEST_F(Arkit, APlainPoseGivesItsOwnShape) {
  for (double jaw : {0.1, 0.25, 0.5, 0.75, 1.0}) {
    const ArkitFrame f = solver.solve({{"jaw", jaw}});
    double others = 0;
    for (int k = 0; k < kArkitCount; ++k) others += f.weights[k];
    others -= weightOf(f, "jawOpen");
    EXPECT_NEAR(weightOf(f, "jawOpen"), jaw, 0.02) << jaw;
    EXPECT_LT(others, 0.05) << "jaw " << jaw << ": the rest of the weight";
  }
  const ArkitFrame smile = solver.solve({{"zygomatic_major_l", 0.6}});
  EXPECT_NEAR(weightOf(smile, "mouthSmileLeft"), 0.6, 0.02);
  EXPECT_LT(weightOf(smile, "mouthSmileRight"), 0.02) << "ARKit's Left is the face's own left";
  const ArkitFrame pucker = solver.solve({{"orbicularis_oris", 0.8}});
  EXPECT_NEAR(weightOf(pucker, "mouthPucker"), 0.8, 0.02);
  const ArkitFrame brows = solver.solve({{"blink", 0.7}, {"frontalis_inner_l", 0.4}, {"frontalis_inner_r", 0.2}});
  EXPECT_DOUBLE_EQ(weightOf(brows, "eyeBlinkLeft"), 0.7);
  EXPECT_DOUBLE_EQ(weightOf(brows, "eyeBlinkRight"), 0.7);
  EXPECT_NEAR(weightOf(brows, "browInnerUp"), 0.3, 1e-12);
}

// A synthetic sync: the phonetic keys of a line of mouth shapes, plain and coarticulated.
std::vector<speechmap::FrameTracks> syntheticSyncs() {
  const char* shapes = "XADBFCGEHAFDBX";
  std::vector<speechmap::PhoneInterval> phones;
  for (int k = 0; shapes[k]; ++k)
    if (shapes[k] != 'X') phones.push_back({0.2 + 0.18 * k, 0.38 + 0.18 * k, std::string("rhubarb:") + shapes[k], ""});
  std::vector<speechmap::FrameTracks> syncs;
  for (bool blend : {false, true}) {
    speechmap::PhoneticOptions o;
    o.coarticulation = blend;
    syncs.push_back(speechmap::sampleTracks(
        speechmap::phoneticTracks(phones, speechmap::defaultVisemeTable(), 25, 70, o), 25, 70, "phonetic"));
  }
  return syncs;
}

// The stated error (README, export): every frame of speech within 1.25 mm RMS of the model
// over the 21 mouth points.
TEST_F(Arkit, TheWeightsReproduceTheModelsMouthWithinTheStatedError) {
  const std::vector<face::Vec3> rest = measured(model, {});
  double worst = 0, sum = 0;
  int frames = 0;
  for (const speechmap::FrameTracks& sync : syntheticSyncs())
    for (int f = 0; f < sync.frame_count; ++f) {
      const face::Pose pose = speechmap::snapshot(sync, f);
      const ArkitFrame frame = solver.solve(pose);
      for (double w : frame.weights) ASSERT_TRUE(w >= 0 && w <= 1) << w;
      // The blend, made here from the basis: rest + sum of weight x displacement.
      std::vector<face::Vec3> blend = rest;
      for (const ArkitShape& shape : solver.basis())
        for (std::size_t k = 0; k < blend.size(); ++k) blend[k] += weightOf(frame, shape.name) * shape.displacement_mm[k];
      const double error = rms(blend, measured(model, pose));
      EXPECT_NEAR(error, frame.fit_rms_mm, 1e-9) << "the reported error is the blend's";
      EXPECT_LT(error, 1.25) << "frame " << f;
      worst = std::max(worst, error), sum += error, ++frames;
    }
  std::printf("ARKit blend against the model on %d frames of synthetic speech: mean %.3f mm, worst %.3f mm RMS\n",
              frames, sum / frames, worst);
}

TEST(BoundedLeastSquares, MeetsTheOptimalityConditions) {
  std::mt19937 random(7);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 3 + trial % 15, m = 2 * n + 5;
    Eigen::MatrixXd A(m, n);
    Eigen::VectorXd d(m);
    for (int i = 0; i < m; ++i) {
      d[i] = 3 * normal(random);
      for (int j = 0; j < n; ++j) A(i, j) = normal(random) + (j > 0 && j % 3 == 0 ? 2 * A(i, 0) : 0);  // some alike
    }
    const Eigen::MatrixXd G = A.transpose() * A;
    const Eigen::VectorXd c = A.transpose() * d;
    const Eigen::VectorXd w = detail::boundedLeastSquares(G, c, 0.0, 1.0);
    const Eigen::VectorXd gradient = G * w - c;
    const double tolerance = 1e-7 * G.diagonal().maxCoeff();
    for (int i = 0; i < n; ++i) {
      ASSERT_GE(w[i], 0.0);
      ASSERT_LE(w[i], 1.0);
      if (w[i] > 0 && w[i] < 1) {
        EXPECT_LT(std::abs(gradient[i]), tolerance) << "free, trial " << trial;
      }
      if (w[i] == 0) {
        EXPECT_GT(gradient[i], -tolerance) << "at 0, trial " << trial;
      }
      if (w[i] == 1) {
        EXPECT_LT(gradient[i], tolerance) << "at 1, trial " << trial;
      }
    }
  }
}

class Visemes : public ::testing::Test {
 protected:
  face::MouthModel model{face::defaultRig()};
  VisemeWeigher weigher{model, speechmap::defaultVisemeTable()};

  std::string top(const face::Pose& pose, const std::string& hint) {
    const auto w = weigher.weigh(face::measureMouth(model, pose), hint);
    double sum = 0;
    for (double x : w) sum += x;
    EXPECT_NEAR(sum, 1.0, 1e-12);
    return ovrVisemeNames()[std::max_element(w.begin(), w.end()) - w.begin()];
  }
};

TEST_F(Visemes, TheMouthAndTheHintChooseTheViseme) {
  ASSERT_EQ(ovrVisemeNames().size(), 15u);
  const speechmap::VisemeTable& table = speechmap::defaultVisemeTable();
  EXPECT_EQ(top({}, ""), "sil");
  EXPECT_EQ(top(table.preset("open"), ""), "aa");
  EXPECT_EQ(top(table.preset("rounded"), ""), "ou");
  EXPECT_EQ(top(table.preset("closed"), "closed"), "PP");
  EXPECT_EQ(top(table.preset("fv"), "F"), "FF");  // a phone as the hint
  EXPECT_EQ(top(table.preset("l"), "rhubarb:H"), "nn");
  EXPECT_EQ(top(table.preset("open_mid"), "open_mid"), "E");
  EXPECT_THROW(weigher.weigh(face::measureMouth(model, {}), "QQ"), std::runtime_error);
}

}  // namespace
}  // namespace phonoscope::exporters
