// The mouth model's behaviour: rest shape, symmetry, the direction each muscle moves the
// mouth, the jaw, the width-protrusion tie, exact derivatives, and Fromkin's vowels.
#include "face/measurements.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace phonoscope::face;

namespace {

const MouthModel& model() {
  static const MouthModel m(defaultRig());
  return m;
}

MouthMeasures measure(const Pose& pose) { return measureMouth(model(), pose); }

Vec3 point(const MouthMeasures& m, const std::string& name) { return m.points.at(name); }

}  // namespace

TEST(MouthModel, RestMouthIsClosedAndAboutFiftyWide) {
  MouthMeasures rest = measure({});
  EXPECT_NEAR(rest.height_mm, 0, 0.1);
  EXPECT_NEAR(rest.area_mm2, 0, 0.5);
  EXPECT_NEAR(rest.width_mm, 50, 2);
  EXPECT_NEAR(rest.protrusion_mm, 0, 1e-12);
}

TEST(MouthModel, SymmetricTensionsGiveAMirrorSymmetricMouth) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> t(0, 1);
  for (int trial = 0; trial < 20; ++trial) {
    double z = t(rng), d = t(rng), r = t(rng);
    MouthMeasures m = measure({{"jaw", t(rng)}, {"orbicularis_oris", t(rng)},
                               {"zygomatic_major_l", z}, {"zygomatic_major_r", z},
                               {"depressor_anguli_l", d}, {"depressor_anguli_r", d},
                               {"risorius_l", r}, {"risorius_r", r}});
    // dlib order: outer_k mirrors outer_(6-k) (mod 12), inner_k mirrors inner_(4-k) (mod 8).
    for (int k = 0; k < 12; ++k) {
      Vec3 a = point(m, "outer_" + std::to_string(k));
      Vec3 b = point(m, "outer_" + std::to_string((18 - k) % 12));
      EXPECT_NEAR(a.x(), -b.x(), 1e-9);
      EXPECT_NEAR(a.y(), b.y(), 1e-9);
      EXPECT_NEAR(a.z(), b.z(), 1e-9);
    }
    for (int k = 0; k < 8; ++k) {
      Vec3 a = point(m, "inner_" + std::to_string(k));
      Vec3 b = point(m, "inner_" + std::to_string((12 - k) % 8));
      EXPECT_NEAR(a.x(), -b.x(), 1e-9);
      EXPECT_NEAR(a.y(), b.y(), 1e-9);
    }
  }
}

TEST(MouthModel, LeftOnlyTensionsMoveTheLeftCornerOnly) {
  MouthMeasures rest = measure({});
  for (const char* muscle : {"zygomatic_major_l", "depressor_anguli_l", "risorius_l"}) {
    MouthMeasures m = measure({{muscle, 1.0}});
    EXPECT_GT((point(m, "corner_l") - point(rest, "corner_l")).norm(), 3) << muscle;
    EXPECT_LT((point(m, "corner_r") - point(rest, "corner_r")).norm(), 1e-9) << muscle;
  }
}

TEST(MouthModel, JawOpensSmoothlyWithCornersDroppingAboutHalfAsFar) {
  MouthMeasures rest = measure({});
  double previous = 0, previousStep = 0;
  for (int k = 1; k <= 20; ++k) {
    double jaw = k / 20.0;
    MouthMeasures m = measure({{"jaw", jaw}});
    EXPECT_GT(m.height_mm, previous) << jaw;
    double step = m.height_mm - previous;
    if (k > 1) {
      EXPECT_NEAR(step, previousStep, 0.25 * previousStep) << "not smooth at " << jaw;
    }
    previous = m.height_mm, previousStep = step;
    double lipDrop = point(rest, "lower_inner_mid").y() - point(m, "lower_inner_mid").y();
    double cornerDrop = point(rest, "corner_l").y() - point(m, "corner_l").y();
    EXPECT_NEAR(cornerDrop / lipDrop, 0.5, 0.1) << jaw;
    // The upper lip stays with the skull at the centre.
    EXPECT_NEAR(point(m, "upper_inner_mid").y(), point(rest, "upper_inner_mid").y(), 1e-9);
  }
}

TEST(MouthModel, EachMuscleMovesTheCornersItsWay) {
  MouthMeasures rest = measure({});
  auto both = [](const std::string& muscle, double t) {
    return Pose{{muscle + "_l", t}, {muscle + "_r", t}};
  };
  MouthMeasures zyg = measure(both("zygomatic_major", 0.7));
  EXPECT_GT(zyg.width_mm, rest.width_mm + 3);
  EXPECT_GT(point(zyg, "corner_l").y(), point(rest, "corner_l").y() + 3);
  MouthMeasures dep = measure(both("depressor_anguli", 0.7));
  EXPECT_LT(point(dep, "corner_l").y(), point(rest, "corner_l").y() - 3);
  MouthMeasures ris = measure(both("risorius", 0.7));
  EXPECT_GT(ris.width_mm, rest.width_mm + 5);
  EXPECT_NEAR(point(ris, "corner_l").y(), point(rest, "corner_l").y(), 1.0);
}

TEST(MouthModel, OrbicularisNarrowsTheMouthAndTheWidthTieProtrudesTheLips) {
  double previousWidth = measure({}).width_mm, previousProtrusion = 0;
  for (double t : {0.2, 0.4, 0.6, 0.8, 1.0}) {
    MouthMeasures m = measure({{"orbicularis_oris", t}});
    EXPECT_LT(m.width_mm, previousWidth) << t;
    EXPECT_GT(m.protrusion_mm, previousProtrusion) << t;
    // Protrusion follows the narrowing: gain * (W_rest - W) at the lip centre.
    double expected = model().rig().protrusion.gain * (model().restWidth() - m.width_mm);
    EXPECT_NEAR(m.protrusion_mm, expected, 0.15 * expected + 0.2) << t;
    previousWidth = m.width_mm, previousProtrusion = m.protrusion_mm;
  }
  // Spreading muscles widen the mouth: no pout.
  EXPECT_NEAR(measure({{"risorius_l", 1}, {"risorius_r", 1}}).protrusion_mm, 0, 1e-9);
}

TEST(MouthModel, AreaIsAboutFromkinsEllipseEstimate) {
  // Fromkin's area ~ 0.7 H W (thesis Table 4).
  for (Pose p : {Pose{{"jaw", 0.3}}, Pose{{"jaw", 0.35}, {"orbicularis_oris", 0.3}},
                 Pose{{"jaw", 0.2}, {"orbicularis_oris", 0.7}}}) {
    MouthMeasures m = measure(p);
    EXPECT_NEAR(m.area_mm2, 0.7 * m.height_mm * m.width_mm, 0.2 * m.area_mm2);
  }
}

TEST(MouthModel, JetDerivativesMatchFiniteDifferences) {
  using Jet = ceres::Jet<double, 8>;
  const MouthModel& m = model();
  const int n = m.parameterCount();
  std::vector<double> x(n, 0.0);
  const std::vector<std::string>& names = mouthParameters();
  std::vector<int> index;
  for (const auto& name : names)
    index.push_back(std::find(m.parameterNames().begin(), m.parameterNames().end(), name) -
                    m.parameterNames().begin());
  std::vector<double> values = {0.3, 0.4, 0.2, 0.5, 0.1, 0.3, 0.25, 0.15};
  for (int k = 0; k < 8; ++k) x[index[k]] = values[k];
  std::vector<Jet> xj(n);
  for (int i = 0; i < n; ++i) xj[i] = Jet(x[i]);
  for (int k = 0; k < 8; ++k) xj[index[k]].v[k] = 1;
  const size_t points = m.pointNames().size();
  std::vector<Eigen::Matrix<Jet, 3, 1>> cj(m.controlCount()), pj(points);
  m.evaluate(xj.data(), cj.data(), pj.data());
  auto evaluate = [&](const std::vector<double>& params) {
    std::vector<Vec3> c(m.controlCount()), p(points);
    m.evaluate(params.data(), c.data(), p.data());
    return p;
  };
  const double h = 1e-6;
  for (int k = 0; k < 8; ++k) {
    std::vector<double> lo = x, hi = x;
    lo[index[k]] -= h, hi[index[k]] += h;
    auto a = evaluate(lo), b = evaluate(hi);
    for (size_t p = 0; p < points; ++p)
      for (int d = 0; d < 3; ++d)
        EXPECT_NEAR(pj[p][d].v[k], (b[p][d] - a[p][d]) / (2 * h), 1e-5)
            << names[k] << " at " << m.pointNames()[p];
  }
}

// Fromkin's vowels (thesis Table 4): width and inner opening height, reached by some
// tension set found here by a coarse search over the jaw and the orbicularis oris with
// the spreading muscles, then coordinate descent.
TEST(MouthModel, ReachesEveryFromkinVowel) {
  struct Vowel { const char* name; double width, height; };
  const Vowel vowels[] = {{"a", 41, 11}, {"e", 40, 9}, {"i", 40, 8}, {"o", 24, 6}, {"u", 16, 4}};
  const std::vector<std::string> params = {"jaw", "orbicularis_oris", "risorius", "zygomatic_major"};
  auto poseOf = [](const std::vector<double>& v) {
    return Pose{{"jaw", v[0]}, {"orbicularis_oris", v[1]}, {"risorius_l", v[2]},
                {"risorius_r", v[2]}, {"zygomatic_major_l", v[3]}, {"zygomatic_major_r", v[3]}};
  };
  for (const Vowel& vowel : vowels) {
    auto cost = [&](const std::vector<double>& v) {
      MouthMeasures m = measure(poseOf(v));
      double dw = (m.width_mm - vowel.width) / vowel.width, dh = (m.height_mm - vowel.height) / vowel.height;
      return dw * dw + dh * dh;
    };
    std::vector<double> best = {0, 0, 0, 0};
    for (double j = 0; j <= 1.0; j += 0.05)
      for (double o = 0; o <= 1.0; o += 0.05) {
        std::vector<double> v = {j, o, 0, 0};
        if (cost(v) < cost(best)) best = v;
      }
    for (double step = 0.05; step > 1e-4; step /= 2)
      for (int round = 0; round < 4; ++round)
        for (size_t k = 0; k < best.size(); ++k)
          for (double s : {-step, step}) {
            std::vector<double> v = best;
            v[k] = std::clamp(v[k] + s, 0.0, 1.0);
            if (cost(v) < cost(best)) best = v;
          }
    MouthMeasures m = measure(poseOf(best));
    EXPECT_NEAR(m.width_mm, vowel.width, 0.05 * vowel.width) << vowel.name;
    EXPECT_NEAR(m.height_mm, vowel.height, 0.05 * vowel.height) << vowel.name;
  }
}

TEST(MouthModel, RejectsUnknownAndOutOfRangeParameters) {
  EXPECT_THROW(measure({{"jaws", 0.5}}), std::runtime_error);
  EXPECT_THROW(measure({{"jaw", 1.5}}), std::runtime_error);
  EXPECT_THROW(measure({{"jaw", -0.1}}), std::runtime_error);
  EXPECT_THROW(measure({{"jaw", std::nan("")}}), std::runtime_error);
}

TEST(MouthModel, EveryExpressionIsAValidPoseOfTheDefaultRig) {
  for (const std::string& name : expressionNames()) {
    Pose pose = expressionPose(name);
    EXPECT_FALSE(pose.empty()) << name;
    EXPECT_NO_THROW(parameterVector(model().rig(), pose)) << name;
  }
  // Happy raises the corners, sad lowers them (thesis 4.6).
  double rest = point(measure({}), "corner_l").y();
  EXPECT_GT(point(measure(expressionPose("happy")), "corner_l").y(), rest + 2);
  EXPECT_LT(point(measure(expressionPose("sad")), "corner_l").y(), rest - 2);
  EXPECT_THROW(expressionPose("bored"), std::runtime_error);
}
