// Bad keys get a clear error naming the key and the problem; a key the solver cannot
// finish is reported in the result, never dropped.
#include "fitting/fit.h"
#include "synthetic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace phonoscope::fitting {
namespace {

const face::MouthModel& model() {
  static const face::MouthModel m(face::defaultRig());
  return m;
}

keys::KeySet goodKeys() {
  std::mt19937 rng(9);
  return synthetic::keySet(model(), {{}, {{"jaw", 0.4}}, {{"orbicularis_oris", 0.5}}}, synthetic::KeyOptions{}, rng);
}

// The message fitKeys throws for `keys`, or "" when it does not throw.
std::string fitError(const keys::KeySet& keys, const FitOptions& options = {}) {
  try {
    fitKeys(keys, model(), options, "keys.json");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\" lacks \"" << part << "\"";
}

TEST(BadInput, NonFiniteCoordinatesNameTheKeyAndPoint) {
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    keys::KeySet keys = goodKeys();
    keys.keys[1].points["outer_9"].y() = bad;
    std::string e = fitError(keys);
    EXPECT_TRUE(Contains(e, "keys.json: key 1 (frame 5): "));
    EXPECT_TRUE(Contains(e, "outer_9"));
    EXPECT_TRUE(Contains(e, "non-finite"));
  }
  keys::KeySet keys = goodKeys();
  keys.keys[2].reference["ref_nose_tip"].x() = std::nan("");
  EXPECT_TRUE(Contains(fitError(keys), "key 2 (frame 10): reference point ref_nose_tip"));
}

TEST(BadInput, FramesOutOfOrderOrDuplicated) {
  keys::KeySet keys = goodKeys();
  std::swap(keys.keys[1], keys.keys[2]);
  EXPECT_TRUE(Contains(fitError(keys), "key 2 (frame 5): out of order"));
  keys = goodKeys();
  keys.keys[2].frame = 5;
  keys.keys[2].time_s = 0.2;
  EXPECT_TRUE(Contains(fitError(keys), "key 2 (frame 5): duplicates the frame of key 1"));
}

TEST(BadInput, TooFewPointsForTheFit) {
  keys::KeySet keys = goodKeys();
  keys::MouthKey& key = keys.keys[2];
  key.points = {{"outer_0", key.points.at("outer_0")}, {"outer_6", key.points.at("outer_6")}};
  keys::deriveAliases(key);
  EXPECT_EQ(fitError(keys), "keys.json: key 2 (frame 10): 2 mouth point(s); the fit needs at least 3, "
                            "or a width or height");
}

TEST(BadInput, ZeroImageSize) {
  keys::KeySet keys = goodKeys();
  keys.image_width = 0;
  EXPECT_TRUE(Contains(fitError(keys), "keys.json: image size must be positive"));
}

TEST(BadInput, NoNeutralKeyWhenEveryMouthIsOpen) {
  std::mt19937 rng(10);
  synthetic::KeyOptions options;
  options.references = synthetic::References::kNone;
  keys::KeySet keys = synthetic::keySet(model(), {{{"jaw", 0.5}}, {{"jaw", 0.7}}}, options, rng);
  EXPECT_TRUE(Contains(fitError(keys), "keys.json: no neutral (closed-mouth) key"));
}

TEST(BadInput, KeysMustShareReferencePointsWithTheNeutral) {
  std::mt19937 rng(11);
  synthetic::KeyOptions options;
  options.references = synthetic::References::kAnonymous;
  keys::KeySet keys = synthetic::keySet(model(), {{}, {{"jaw", 0.5}}}, options, rng);
  keys.keys[1].reference = {{"ref_0", keys.keys[1].reference.at("ref_0")}};
  EXPECT_TRUE(Contains(fitError(keys), "keys.json: key 1 (frame 5): shares 1 reference point(s) with the "
                                       "neutral key (frame 0); removing head motion needs 2"));
}

TEST(BadInput, ARigWithoutTheMouthSet) {
  face::Rig rig = face::defaultRig();
  rig.linear.erase(std::remove_if(rig.linear.begin(), rig.linear.end(),
                                  [](const face::LinearMuscle& m) { return m.parameter == "risorius_l"; }),
                   rig.linear.end());
  const face::MouthModel partial(rig);
  try {
    fitKeys(goodKeys(), partial, {}, "keys.json");
    FAIL() << "risorius_l is missing";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(std::string(e.what()), "keys.json: the rig has no mouth parameter \"risorius_l\""));
  }
}

TEST(BadInput, AKeyThatDoesNotConvergeIsReportedNotDropped) {
  keys::KeySet keys = goodKeys();
  FitOptions options;
  options.max_iterations = 1;
  FitResult result = fitKeys(keys, model(), options, "keys.json");
  ASSERT_EQ(result.keys.size(), keys.keys.size());
  EXPECT_GT(result.summary.unconverged, 0);
  for (const KeyFit& fit : result.keys) {
    if (fit.converged) continue;
    EXPECT_EQ(fit.problem, "no convergence in 1 iterations");
    EXPECT_EQ(fit.tensions.size(), 8u) << "its tensions so far are kept";
  }
}

}  // namespace
}  // namespace phonoscope::fitting
