// Importers: dlib 68 points, Brooke & Summerfield's 12, bare measures, CSV columns; and the
// mouth measures taken from points.
#include "keys/keys.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <set>

namespace keys = phonoscope::keys;

TEST(Dlib68, LipsAreOuterAndInnerInOrderAndNoseEyesAreReference) {
  for (int i = 48; i <= 59; ++i) EXPECT_EQ(keys::dlib68PointName(i), "outer_" + std::to_string(i - 48));
  for (int i = 60; i <= 67; ++i) EXPECT_EQ(keys::dlib68PointName(i), "inner_" + std::to_string(i - 60));
  for (int i = 27; i <= 35; ++i) EXPECT_EQ(keys::dlib68PointName(i), "ref_nose_" + std::to_string(i - 27));
  for (int i = 36; i <= 47; ++i) EXPECT_EQ(keys::dlib68PointName(i), "ref_eye_" + std::to_string(i - 36));
  EXPECT_EQ(keys::dlib68PointName(8), "jaw");
  EXPECT_EQ(keys::dlib68PointName(0), "");
  EXPECT_EQ(keys::dlib68PointName(20), "");
  EXPECT_THROW(keys::dlib68PointName(68), std::runtime_error);
}

TEST(Dlib68, FullSetGivesLipsReferenceAndAliases) {
  std::map<int, Eigen::Vector2d> points;
  for (int i = 0; i < 68; ++i) points[i] = {double(i), 2.0 * i};
  keys::MouthKey key = keys::keyFromDlib68(4, 0.16, points);
  EXPECT_EQ(key.points.size(), 12u + 8u + 1u + 6u);  // lips, jaw, aliases
  EXPECT_EQ(key.reference.size(), 21u);
  EXPECT_EQ(key.points.at("corner_r"), Eigen::Vector2d(48, 96));  // dlib 48: subject's right corner
  EXPECT_EQ(key.points.at("corner_l"), Eigen::Vector2d(54, 108));
  EXPECT_EQ(key.points.at("upper_outer_mid"), Eigen::Vector2d(51, 102));
  EXPECT_EQ(key.points.at("lower_outer_mid"), Eigen::Vector2d(57, 114));
  EXPECT_EQ(key.points.at("upper_inner_mid"), Eigen::Vector2d(62, 124));
  EXPECT_EQ(key.points.at("lower_inner_mid"), Eigen::Vector2d(66, 132));
}

TEST(Dlib68, PartialSetKeepsWhatIsThere) {
  keys::MouthKey key = keys::keyFromDlib68(0, 0, {{48, {1, 1}}, {36, {5, 5}}, {3, {9, 9}}});
  EXPECT_EQ(key.points.size(), 2u);  // outer_0 and corner_r
  EXPECT_EQ(key.reference.size(), 1u);
}

TEST(BrookeSummerfield, NamesAreKnownAndMirrorAcrossTheMouth) {
  std::set<std::string> known(keys::mouthPointNames().begin(), keys::mouthPointNames().end());
  for (int n = 1; n <= 12; ++n) {
    std::string r = keys::brookeSummerfieldPointName(n, keys::Side::kRight);
    std::string l = keys::brookeSummerfieldPointName(n, keys::Side::kLeft);
    EXPECT_TRUE(known.count(r)) << r;
    EXPECT_TRUE(known.count(l)) << l;
    bool centre = n == 1 || n == 2 || n == 6 || n == 9 || n == 10;
    EXPECT_EQ(r == l, centre) << n;
  }
  EXPECT_EQ(keys::brookeSummerfieldPointName(5, keys::Side::kRight), "outer_0");  // the corner
  EXPECT_EQ(keys::brookeSummerfieldPointName(5, keys::Side::kLeft), "outer_6");
  EXPECT_EQ(keys::brookeSummerfieldPointName(2, keys::Side::kRight), "outer_3");  // upper centre
  EXPECT_EQ(keys::brookeSummerfieldPointName(10, keys::Side::kLeft), "inner_6");  // lower inner centre
  EXPECT_THROW(keys::brookeSummerfieldPointName(13, keys::Side::kRight), std::runtime_error);
  EXPECT_EQ(keys::brookeSummerfieldReferenceName("temple", keys::Side::kLeft), "ref_temple_l");
  EXPECT_THROW(keys::brookeSummerfieldReferenceName("ear", keys::Side::kLeft), std::runtime_error);
}

TEST(BrookeSummerfield, KeyHasPointsMarksAndAliases) {
  keys::MouthKey key = keys::keyFromBrookeSummerfield(2, 0.08, {{5, {10, 20}}, {9, {30, 18}}}, {{"nose", {30, 0}}});
  EXPECT_EQ(key.points.at("corner_r"), Eigen::Vector2d(10, 20));
  EXPECT_EQ(key.points.at("upper_inner_mid"), Eigen::Vector2d(30, 18));
  EXPECT_EQ(key.reference.at("ref_nose"), Eigen::Vector2d(30, 0));
}

namespace {

// A mouth of width w and inner opening h, centred at c and turned by angle a (image
// coordinates, y down): corners on the axis, inner pairs h apart across it.
keys::MouthKey mouth(double w, double h, Eigen::Vector2d c, double a) {
  Eigen::Rotation2Dd turn(a);
  auto at = [&](double x, double y) { return Eigen::Vector2d(c + turn * Eigen::Vector2d(x, y)); };
  keys::MouthKey key;
  key.points["outer_0"] = at(-w / 2, 0);
  key.points["outer_6"] = at(w / 2, 0);
  key.points["inner_0"] = at(-0.4 * w, 0);
  key.points["inner_4"] = at(0.4 * w, 0);
  const double xs[3] = {-0.2 * w, 0, 0.2 * w};
  for (int k = 0; k < 3; ++k) {
    key.points["inner_" + std::to_string(1 + k)] = at(xs[k], -h / 2);  // upper lip: up in the image
    key.points["inner_" + std::to_string(7 - k)] = at(xs[k], h / 2);
  }
  return key;
}

}  // namespace

TEST(Measures, WidthAndOpeningFromPointsAtAnyHeadTilt) {
  for (double a : {0.0, 0.3, -0.5}) {
    keys::MouthKey key = mouth(48, 9, {170, 210}, a);
    EXPECT_NEAR(*keys::mouthWidth(key), 48, 1e-9);
    EXPECT_NEAR(*keys::innerOpening(key), 9, 1e-9) << a;
    EXPECT_NEAR(*keys::innerOpening(mouth(48, -2, {170, 210}, a)), -2, 1e-9);  // overlapping lips
  }
}

TEST(Measures, BareMeasuresWinAndMissingPointsGiveNothing) {
  keys::MouthKey key = keys::keyFromMeasures(0, 0, 41, 11);
  EXPECT_EQ(*keys::mouthWidth(key), 41);
  EXPECT_EQ(*keys::innerOpening(key), 11);
  keys::MouthKey corners_only;
  corners_only.points["outer_0"] = {0, 0};
  EXPECT_FALSE(keys::mouthWidth(corners_only));
  EXPECT_FALSE(keys::innerOpening(corners_only));
}

TEST(Csv, DlibBrookeSummerfieldAndMeasureColumnsMapToNames) {
  std::string text =
      "# fps: 30\n# image_width: 640\n# image_height: 480\n# bs_side: left\n"
      "frame,dlib_48_x,dlib_48_y,dlib_3_x,dlib_3_y,bs_5_x,bs_5_y,bs_ref_temple_x,bs_ref_temple_y,width_px,height_px\n"
      "0,100,200,1,2,160,201,50,60,60,4\n"
      "6,,,1,2,161,202,,,61,5\n";
  keys::KeySet set = keys::keysFromCsv(text, "mem.csv");
  EXPECT_EQ(set.fps, 30);
  EXPECT_EQ(set.units, "px");
  ASSERT_EQ(set.keys.size(), 2u);
  EXPECT_EQ(set.keys[0].points.at("corner_r"), Eigen::Vector2d(100, 200));
  EXPECT_EQ(set.keys[0].points.at("corner_l"), Eigen::Vector2d(160, 201));  // B&S 5 on the left
  EXPECT_EQ(set.keys[0].reference.at("ref_temple_l"), Eigen::Vector2d(50, 60));
  EXPECT_FALSE(set.keys[1].points.count("outer_0"));  // empty cells: missing point
  EXPECT_DOUBLE_EQ(set.keys[1].time_s, 0.2);
  EXPECT_DOUBLE_EQ(*set.keys[1].height, 5);
}

TEST(Csv, FromkinStyleMillimetreMeasures) {
  keys::KeySet set = keys::keysFromCsv("# fps: 25\nframe,width_mm,height_mm\n0,41,11\n10,24,6\n", "fromkin.csv");
  EXPECT_EQ(set.units, "mm");
  EXPECT_EQ(*set.keys[1].width, 24);
}
