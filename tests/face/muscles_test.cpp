// The muscle fields against the formulas of SPEC 2.2-2.4 at hand-computed points.
#include "face/muscles.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace phonoscope::face;

namespace {

LinearMuscle straightMuscle() {
  LinearMuscle m;
  m.attachment = {0, 0, 0};
  m.insertion = {10, 0, 0};
  m.zone_deg = 45;
  m.fall_start = 10;
  m.fall_finish = 20;
  m.spring = 1;
  m.elasticity = 1;
  m.max_contraction = 5;
  return m;
}

Vec3 moved(const Influence& f, double tension) { return displacement(f, tension); }

Vec3 atAngle(double degrees, double distance) {
  double a = degrees * M_PI / 180;
  return {distance * std::cos(a), distance * std::sin(a), 0};
}

}  // namespace

TEST(LinearMuscle, NoMotionAtTheBoneBeyondFallFinishOrOutsideTheZone) {
  LinearMuscle m = straightMuscle();
  EXPECT_EQ(moved(linearInfluence(m, {0, 0, 0}), 1).norm(), 0);
  EXPECT_EQ(moved(linearInfluence(m, {20, 0, 0}), 1).norm(), 0);
  EXPECT_EQ(moved(linearInfluence(m, {25, 0, 0}), 1).norm(), 0);
  EXPECT_EQ(moved(linearInfluence(m, atAngle(46, 10)), 1).norm(), 0);
  EXPECT_EQ(moved(linearInfluence(m, {-10, 0, 0}), 1).norm(), 0);
}

TEST(LinearMuscle, HandComputedValues) {
  LinearMuscle m = straightMuscle();
  // On the axis at Rs: A = 1, R = 1: the full contraction toward V1.
  Vec3 d = moved(linearInfluence(m, {10, 0, 0}), 1);
  EXPECT_NEAR(d.x(), -5, 1e-12);
  EXPECT_NEAR(d.y(), 0, 1e-12);
  // Halfway from Rs to Rf: R = cos(pi/4).
  EXPECT_NEAR(moved(linearInfluence(m, {15, 0, 0}), 1).norm(), 5 * std::sqrt(0.5), 1e-12);
  // Halfway from V1 to Rs: R = cos(pi/4).
  EXPECT_NEAR(moved(linearInfluence(m, {5, 0, 0}), 1).norm(), 5 * std::sqrt(0.5), 1e-12);
  // Half the zone angle at Rs: A = cos(pi/4), along the line back to V1.
  Vec3 p = atAngle(22.5, 10);
  Vec3 q = moved(linearInfluence(m, p), 1);
  EXPECT_NEAR(q.norm(), 5 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(q.normalized().dot(-p.normalized()), 1, 1e-12);
  // Linear in the tension and in the spring constant.
  EXPECT_NEAR(moved(linearInfluence(m, {15, 0, 0}), 0.4).norm(), 0.4 * 5 * std::sqrt(0.5), 1e-12);
  m.spring = 0.5;
  EXPECT_NEAR(moved(linearInfluence(m, {10, 0, 0}), 1).norm(), 2.5, 1e-12);
}

TEST(LinearMuscle, PeaksAtFallStartOnTheAxis) {
  LinearMuscle m = straightMuscle();
  double best = 0, bestD = 0;
  for (double d = 0.1; d < 20; d += 0.1) {
    double x = moved(linearInfluence(m, {d, 0, 0}), 1).norm();
    if (x > best) best = x, bestD = d;
  }
  EXPECT_NEAR(bestD, m.fall_start, 0.11);
}

TEST(LinearMuscle, ElasticityExponentReducesTheFalloff) {
  LinearMuscle soft = straightMuscle(), stiff = straightMuscle();
  stiff.elasticity = 3;
  for (double d : {3.0, 7.0, 13.0, 18.0}) {
    double a = moved(linearInfluence(soft, {d, 0, 0}), 1).norm();
    double b = moved(linearInfluence(stiff, {d, 0, 0}), 1).norm();
    EXPECT_LT(b, a) << d;
    EXPECT_NEAR(b, 5 * std::pow(a / 5, 3), 1e-12) << d;
  }
  // At Rs the falloff is 1 whatever the exponent.
  EXPECT_NEAR(moved(linearInfluence(stiff, {10, 0, 0}), 1).norm(), 5, 1e-12);
}

TEST(LinearMuscle, NeverPastTheAttachment) {
  LinearMuscle m = straightMuscle();
  m.max_contraction = 100;
  Vec3 p{4, 0, 0};
  Vec3 end = p + moved(linearInfluence(m, p), 1);
  EXPECT_NEAR(end.norm(), 0, 1e-12);
}

TEST(SphincterMuscle, ZeroAtCentreAndRimMostInBetween) {
  SphincterMuscle m;
  m.centre = {0, 0, 0};
  m.semi_x = 30;
  m.semi_y = 15;
  m.spring = 0.8;
  EXPECT_EQ(moved(sphincterInfluence(m, {0, 0, 0}), 1).norm(), 0);
  EXPECT_EQ(moved(sphincterInfluence(m, {30, 0, 0}), 1).norm(), 0);
  EXPECT_EQ(moved(sphincterInfluence(m, {0, 15, 0}), 1).norm(), 0);
  EXPECT_EQ(moved(sphincterInfluence(m, {0, 20, 0}), 1).norm(), 0);
  // rho = 0.5 on the x axis: F = 0.5, displacement K F (C - P).
  Vec3 d = moved(sphincterInfluence(m, {15, 0, 0}), 1);
  EXPECT_NEAR(d.x(), -0.8 * 0.5 * 15, 1e-12);
  // On the y axis at rho = 0.5 likewise, scaled by the semi-axis.
  EXPECT_NEAR(moved(sphincterInfluence(m, {0, 7.5, 0}), 1).y(), -0.8 * 0.5 * 7.5, 1e-12);
  // Only in the mouth plane: depth is not squeezed.
  EXPECT_NEAR(moved(sphincterInfluence(m, {15, 0, 4}), 1).z(), 0, 1e-12);
  // Along an axis, |d| = K (1 - x/L) x peaks at x = L/2.
  double best = 0, bestX = 0;
  for (double x = 0.5; x < 30; x += 0.5) {
    double v = moved(sphincterInfluence(m, {x, 0, 0}), 1).norm();
    if (v > best) best = v, bestX = x;
  }
  EXPECT_NEAR(bestX, 15, 0.51);
}

TEST(SheetMuscle, AlongTheFibresWithFalloffAcrossAndBeyond) {
  SheetMuscle m;
  m.attachment = {0, 100, 0};
  m.insertion = {0, 50, 0};  // fibres run down from V1; length 50
  m.half_width = 10;
  m.end_extension = 8;
  m.spring = 1;
  m.max_contraction = 6;
  Vec3 d = moved(sheetInfluence(m, {0, 70, 0}), 1);  // on the central fibre
  EXPECT_NEAR(d.y(), 6, 1e-12);
  EXPECT_NEAR(d.x(), 0, 1e-12);
  EXPECT_NEAR(moved(sheetInfluence(m, {5, 70, 0}), 1).norm(), 6 * std::cos(M_PI / 4), 1e-12);
  EXPECT_NEAR(moved(sheetInfluence(m, {0, 46, 0}), 1).norm(), 6 * std::cos(M_PI / 4), 1e-12);
  EXPECT_EQ(moved(sheetInfluence(m, {10, 70, 0}), 1).norm(), 0);
  EXPECT_EQ(moved(sheetInfluence(m, {0, 41, 0}), 1).norm(), 0);
  EXPECT_EQ(moved(sheetInfluence(m, {0, 101, 0}), 1).norm(), 0);
}
