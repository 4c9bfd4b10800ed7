// Keys into model space (SPEC 3): similarity transforms, head-motion compensation from the
// reference points, the neutral key, and the mapping of the neutral mouth onto the model.
#include "fitting/model_space.h"
#include "synthetic.h"

#include <gtest/gtest.h>

#include <cmath>

namespace phonoscope::fitting {
namespace {

using Eigen::Vector2d;

const face::MouthModel& model() {
  static const face::MouthModel m(face::defaultRig());
  return m;
}

Similarity similarity(double scale, double angle, Vector2d offset) {
  Similarity s;
  s.scale = scale;
  s.angle_rad = angle;
  s.offset = offset;
  return s;
}

std::vector<Vector2d> randomPoints(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(-50, 50);
  std::vector<Vector2d> p;
  for (int i = 0; i < n; ++i) p.push_back({u(rng), u(rng)});
  return p;
}

TEST(Similarity, IsRecoveredFromPointsItCarried) {
  std::mt19937 rng(1);
  const Similarity truth = similarity(1.7, 0.4, {12, -30});
  std::vector<Vector2d> from = randomPoints(rng, 6), to;
  for (const Vector2d& p : from) to.push_back(truth.apply(p));
  Similarity s = fitSimilarity(from, to);
  EXPECT_NEAR(s.scale, 1.7, 1e-12);
  EXPECT_NEAR(s.angle_rad, 0.4, 1e-12);
  EXPECT_NEAR((s.offset - truth.offset).norm(), 0, 1e-10);
  // Two points determine it.
  Similarity two = fitSimilarity({from[0], from[1]}, {to[0], to[1]});
  EXPECT_NEAR((two.apply(from[4]) - to[4]).norm(), 0, 1e-9);
}

TEST(Similarity, NeedsTwoDistinctPoints) {
  EXPECT_THROW(fitSimilarity({{1, 1}}, {{2, 2}}), std::runtime_error);
  EXPECT_THROW(fitSimilarity({{1, 1}, {1, 1}}, {{2, 2}, {3, 3}}), std::runtime_error);
  EXPECT_THROW(fitSimilarity({}, {}), std::runtime_error);
}

TEST(Similarity, RobustFitIgnoresAMovingPoint) {
  std::mt19937 rng(2);
  const Similarity truth = similarity(1.1, -0.2, {5, 5});
  std::vector<Vector2d> from = randomPoints(rng, 8), to;
  for (const Vector2d& p : from) to.push_back(truth.apply(p));
  to[3] += Vector2d(0, 15);  // an eyelid in a blink
  Similarity plain = fitSimilarity(from, to), robust = fitSimilarityRobust(from, to);
  const Vector2d probe(20, 30);
  const double plainError = (plain.apply(probe) - truth.apply(probe)).norm();
  const double robustError = (robust.apply(probe) - truth.apply(probe)).norm();
  EXPECT_GT(plainError, 1.0);
  EXPECT_LT(robustError, 0.2 * plainError);
}

TEST(ModelSpace, RestPointsAreTheModelsFrontalRestMouth) {
  keys::NamedPoints rest = frontalRestPoints(model());
  EXPECT_NEAR((rest.at("outer_6") - rest.at("outer_0")).norm(), model().restWidth(), 1e-9);
  EXPECT_NEAR(rest.at("outer_6").x(), 25, 1e-9);
  for (const char* side : {"_l", "_r"})  // the lips meet at the corner
    EXPECT_NEAR((rest.at(std::string("inner_lower_corner") + side) - rest.at(std::string("outer_lower_corner") + side)).norm(), 0, 1e-9);
  EXPECT_EQ(rest.size(), 25u) << "every canonical key point name is on the model";
  EXPECT_GT(rest.at("outer_3").y(), 0);  // upper lip up
  EXPECT_LT(rest.at("jaw").y(), rest.at("outer_9").y());
  EXPECT_FALSE(rest.count("corner_l")) << "aliases are not repeated";
}

TEST(ModelSpace, LandmarkReferencesPlaceKeysWhateverTheCamera) {
  std::mt19937 rng(3);
  synthetic::KeyOptions options;
  options.noise_px = 0;
  options.camera.pixels_per_mm = 2.3;
  options.camera.centre = {100, 210};
  options.head = similarity(1.2, 0.15, {9, -4});  // the head rolled and nearer
  const face::Pose pose = {{"jaw", 0.4}, {"risorius_l", 0.3}};
  keys::KeySet keys = synthetic::keySet(model(), {pose}, options, rng);
  ModelSpace space = toModelSpace(keys, model(), {}, "keys");
  ASSERT_EQ(space.mapping, Mapping::kLandmarks);
  synthetic::KeyOptions plain;
  plain.noise_px = 0;
  plain.camera.pixels_per_mm = 1;
  plain.camera.centre = {0, 0};
  keys::MouthKey truth = synthetic::key(model(), pose, 0, 25, plain, rng);  // image = (X, -Y)
  for (const auto& [name, p] : space.keys[0].points)
    EXPECT_NEAR((p - Vector2d(truth.points.at(name).x(), -truth.points.at(name).y())).norm(), 0, 1e-9) << name;
}

// A sequence with a neutral key and anonymous reference points, the head moving.
keys::KeySet movingHead(std::mt19937& rng, double noise_px, const std::vector<face::Pose>& poses) {
  synthetic::KeyOptions options;
  options.noise_px = noise_px;
  options.references = synthetic::References::kAnonymous;
  keys::KeySet keys = synthetic::keySet(model(), poses, options, rng);
  for (size_t k = 0; k < keys.keys.size(); ++k) {
    options.head = similarity(1 + 0.05 * std::sin(k), 0.1 * std::cos(3.0 * k), {4.0 * k, -3.0 * k});
    keys.keys[k] = synthetic::key(model(), poses[k], keys.keys[k].frame, keys.fps, options, rng);
  }
  return keys;
}

TEST(ModelSpace, HeadMotionIsRemovedThroughTheNeutralKey) {
  std::mt19937 rng(4);
  std::vector<face::Pose> poses = {{}, {{"jaw", 0.5}}, {{"orbicularis_oris", 0.6}}, {{"zygomatic_major_r", 0.5}}};
  keys::KeySet keys = movingHead(rng, 0, poses);
  ModelSpace space = toModelSpace(keys, model(), {}, "keys");
  ASSERT_EQ(space.mapping, Mapping::kNeutral);
  ASSERT_EQ(space.neutral_frame, 0);
  synthetic::KeyOptions plain;
  plain.noise_px = 0;
  plain.camera.pixels_per_mm = 1;
  plain.camera.centre = {0, 0};
  for (size_t k = 0; k < poses.size(); ++k) {
    keys::MouthKey truth = synthetic::key(model(), poses[k], 0, 25, plain, rng);
    for (const auto& [name, p] : space.keys[k].points)
      EXPECT_NEAR((p - Vector2d(truth.points.at(name).x(), -truth.points.at(name).y())).norm(), 0, 1e-6)
          << "key " << k << " " << name;
  }
}

TEST(ModelSpace, RelativeTargetsCancelTheActorsOwnLipShape) {
  std::mt19937 rng(5);
  std::vector<face::Pose> poses = {{}, {{"jaw", 0.4}}};
  keys::KeySet keys = movingHead(rng, 0, poses);
  // An actor whose upper lip is fuller than the model's: the same offset on every key.
  for (keys::MouthKey& key : keys.keys) {
    for (const char* name : {"outer_2", "outer_3", "outer_4"}) key.points[name].y() -= 6;
    key.points.erase("upper_outer_mid");
    keys::deriveAliases(key);
  }
  ModelSpaceOptions relative, absolute;
  absolute.relative_to_neutral = false;
  const keys::NamedPoints rest = frontalRestPoints(model());
  ModelSpace r = toModelSpace(keys, model(), relative, "keys"), a = toModelSpace(keys, model(), absolute, "keys");
  EXPECT_NEAR((r.keys[0].points.at("outer_3") - rest.at("outer_3")).norm(), 0, 1e-9);
  EXPECT_GT((a.keys[0].points.at("outer_3") - rest.at("outer_3")).norm(), 1.0);
  // The open key's lower lip moved the same in both; only the shape offset differs.
  EXPECT_NEAR(r.keys[1].points.at("outer_9").y() - r.keys[0].points.at("outer_9").y(),
              a.keys[1].points.at("outer_9").y() - a.keys[0].points.at("outer_9").y(), 1e-9);
}

TEST(ModelSpace, NeutralKeyIsTheFirstClosedMouthOrTheChosenOne) {
  std::mt19937 rng(6);
  std::vector<face::Pose> poses = {{{"jaw", 0.5}}, {{"jaw", 0.2}}, {}, {{"orbicularis_oris", 0.5}}};
  keys::KeySet keys = movingHead(rng, 0.3, poses);
  EXPECT_EQ(findNeutralKey(keys, {}, "keys"), 2u);
  ModelSpaceOptions chosen;
  chosen.neutral_frame = keys.keys[3].frame;
  EXPECT_EQ(findNeutralKey(keys, chosen, "keys"), 3u);
  chosen.neutral_frame = 999;
  try {
    findNeutralKey(keys, chosen, "keys.json");
    FAIL() << "no key at frame 999";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "keys.json: no key at frame 999 for the neutral key");
  }
}

TEST(ModelSpace, AnOpenSequenceHasNoNeutralKey) {
  std::mt19937 rng(7);
  keys::KeySet keys = movingHead(rng, 0.3, {{{"jaw", 0.5}}, {{"jaw", 0.6}}});
  try {
    toModelSpace(keys, model(), {}, "open.json");
    FAIL() << "every key is open";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("open.json: no neutral (closed-mouth) key: the least open, key 0 (frame 0)"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("--neutral"), std::string::npos);
  }
}

TEST(ModelSpace, PixelMeasuresTakeTheNeutralKeysScale) {
  keys::KeySet keys;
  keys.image_width = 640;
  keys.image_height = 480;
  keys.keys = {keys::keyFromMeasures(0, 0, 100, 1), keys::keyFromMeasures(5, 0.2, 80, 21)};  // 2 px/mm
  ModelSpace space = toModelSpace(keys, model(), {}, "measures.csv");
  EXPECT_EQ(space.neutral_frame, 0);
  EXPECT_NEAR(*space.keys[1].width_mm, 40, 1e-9);
  EXPECT_NEAR(*space.keys[1].height_mm, 10, 1e-9);  // the neutral's 1 px opening is its own
  EXPECT_NEAR(*space.keys[0].height_mm, 0, 1e-9);
}

}  // namespace
}  // namespace phonoscope::fitting
