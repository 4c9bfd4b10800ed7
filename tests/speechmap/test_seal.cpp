// Sealed and tucked lips (speechmap/seal.h, the lower_lip_tuck muscle): measured on the
// default model's mouth, against kSealedMm and the upper teeth's geometry.
#include "speechmap/seal.h"

#include "face/detail/teeth.h"
#include "face/measurements.h"
#include "face/mouth_model.h"
#include "face/rig.h"
#include "speechmap/measure.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace sm = phonoscope::speechmap;
namespace face = phonoscope::face;

namespace {

const face::MouthModel& model() {
  static const face::MouthModel instance(face::defaultRig());
  return instance;
}

double openingOf(const face::Pose& pose) { return face::measureMouth(model(), pose).height_mm; }

// Tracks of `frames` frames with the jaw at `jaw` throughout.
sm::FrameTracks openTracks(int frames, double jaw) {
  sm::FrameTracks t;
  t.fps = 25, t.frame_count = frames, t.method = "phonetic";
  t.tracks["jaw"].assign(frames, jaw);
  t.tracks["orbicularis_oris"].assign(frames, 0.1);
  return t;
}

}  // namespace

TEST(Seal, BilabialsAreTheMiddlesOfMBP) {
  const std::vector<sm::PhoneInterval> phones{{0.0, 0.2, "M", ""}, {0.2, 0.4, "AA1", ""}, {0.4, 0.5, "rhubarb:A", ""},
                                              {0.5, 0.6, "F", ""},  {0.6, 0.7, "P", ""}};
  EXPECT_EQ(sm::bilabialFrames(phones, 25), (std::vector<int>{2, 11, 16}));
}

TEST(Seal, SealedPoseClosesTheLipsAndLeavesASealedPoseAlone) {
  for (double jaw : {0.1, 0.35, 0.8}) {
    const face::Pose open{{"jaw", jaw}, {"risorius_l", 0.5}, {"risorius_r", 0.5}};
    ASSERT_GT(openingOf(open), sm::kSealedMm);
    const face::Pose sealed = sm::sealedPose(open, model());
    EXPECT_LE(openingOf(sealed), sm::kSealedMm + 1e-6) << jaw;
    EXPECT_GT(sealed.at("jaw"), 0.0) << "brought up only as far as needed";
  }
  const face::Pose shut{{"jaw", 0.0}};
  EXPECT_EQ(sm::sealedPose(shut, model()), shut);
}

TEST(Seal, SealLipsSealsWithinAFrameOfEachBilabialAndNowhereElse) {
  sm::FrameTracks t = openTracks(40, 0.3);
  const double before = openingOf(sm::snapshot(t, 30));
  sm::sealLips(t, {10, 25, 99}, model());
  const sm::MouthSeries m = sm::measureTracks(t, model());
  EXPECT_LE(m.opening_mm[10], sm::kSealedMm + 1e-6);
  EXPECT_LE(m.opening_mm[25], sm::kSealedMm + 1e-6);
  EXPECT_NEAR(m.opening_mm[30], before, 1e-9) << "untouched away from the closures";
  // A frame sealed already within the tolerance is enough: nothing else moves.
  sm::FrameTracks again = t;
  sm::sealLips(again, {11}, model());
  EXPECT_EQ(again.tracks, t.tracks);
}

TEST(Seal, ClosuresAreDipsNearTheSpeakersOwnClosedLevel) {
  // A trace whose lips stop 2 mm apart at two closures, with a shallow dip to 7 mm between.
  const std::vector<int> frames{0, 2, 4, 6, 8, 10, 12, 14, 16, 18};
  const std::vector<double> opening{6, 2.1, 9, 11, 7, 12, 10, 2.0, 8, 9};
  EXPECT_EQ(sm::closuresOf(frames, opening), (std::vector<int>{2, 14}));
  EXPECT_TRUE(sm::closuresOf({0, 1}, {3, 3}).empty()) << "a mouth that does not move has no dips";
}

TEST(Tuck, FvBringsTheLowerLipToTheUpperTeeth) {
  // The upper incisors' edge: their lowest point near the midline, and their front there.
  const face::Teeth teeth = face::buildTeeth(face::defaultRig());
  double edge_y = 1e9, front_z = -1e9;
  for (const auto& p : teeth.upper.positions)
    if (std::abs(p.x) < 3) edge_y = std::min(edge_y, double(p.y)), front_z = std::max(front_z, double(p.z));
  const auto lipAt = [&](const face::Pose& pose) { return face::measureMouth(model(), pose).points.at("lower_inner_mid"); };
  const face::Vec3 rest = lipAt({});
  const face::Vec3 fv = lipAt({{"jaw", 0.06}, {"lower_lip_tuck", 0.85}});
  const double restGap = std::hypot(rest.y() - edge_y, rest.z() - front_z);
  const double fvGap = std::hypot(fv.y() - edge_y, fv.z() - front_z);
  std::printf("lower inner lip to the upper incisal edge: rest %.2f mm, f/v %.2f mm\n", restGap, fvGap);
  EXPECT_LT(fvGap, 1.5) << "y " << fv.y() << " z " << fv.z() << " edge " << edge_y << " front " << front_z;
  EXPECT_GT(restGap, 2 * fvGap) << "the tuck moves the lip there; rest does not";
  EXPECT_GE(fv.z(), front_z - 1.5) << "in front of the teeth, not through them";
}
