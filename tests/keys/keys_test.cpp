// The keys format: JSON and CSV round trips, aliases, name order, reading files.
#include "keys/keys.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <unistd.h>

namespace fs = std::filesystem;
namespace keys = phonoscope::keys;

namespace {

// Keys with every kind of content: a full dlib mouth, a partial set, measures only.
keys::KeySet sampleKeys() {
  keys::KeySet set;
  set.fps = 25;
  set.image_width = 360;
  set.image_height = 288;
  set.source = "sample.mpg";
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(100, 250);
  std::map<int, Eigen::Vector2d> dlib;
  for (int i = 0; i < 68; ++i) dlib[i] = {u(rng), u(rng)};
  set.keys.push_back(keys::keyFromDlib68(3, 3 / 25.0, dlib));
  keys::MouthKey partial;
  partial.frame = 9;
  partial.time_s = 9 / 25.0;
  partial.points["corner_l"] = {201.25, 180.5};
  partial.points["corner_r"] = {150.125, 181};
  partial.reference["ref_nose_3"] = {175, 120};
  keys::deriveAliases(partial);
  set.keys.push_back(partial);
  set.keys.push_back(keys::keyFromMeasures(14, 14 / 25.0, 41.5, 11.25));
  return set;
}

void expectSame(const keys::KeySet& a, const keys::KeySet& b, double tolerance) {
  EXPECT_EQ(a.fps, b.fps);
  EXPECT_EQ(a.image_width, b.image_width);
  EXPECT_EQ(a.image_height, b.image_height);
  EXPECT_EQ(a.units, b.units);
  EXPECT_EQ(a.source, b.source);
  ASSERT_EQ(a.keys.size(), b.keys.size());
  for (size_t i = 0; i < a.keys.size(); ++i) {
    const keys::MouthKey &x = a.keys[i], &y = b.keys[i];
    EXPECT_EQ(x.frame, y.frame);
    EXPECT_NEAR(x.time_s, y.time_s, 1e-6);
    ASSERT_EQ(x.points.size(), y.points.size()) << "key " << i;
    for (const auto& [name, p] : x.points) {
      ASSERT_TRUE(y.points.count(name)) << name;
      EXPECT_LE((p - y.points.at(name)).norm(), tolerance) << name;
    }
    ASSERT_EQ(x.reference.size(), y.reference.size());
    for (const auto& [name, p] : x.reference) EXPECT_LE((p - y.reference.at(name)).norm(), tolerance) << name;
    EXPECT_EQ(x.width.has_value(), y.width.has_value());
    if (x.width) {
      EXPECT_NEAR(*x.width, *y.width, tolerance);
    }
    if (x.height) {
      EXPECT_NEAR(*x.height, *y.height, tolerance);
    }
  }
}

struct TempFile {
  explicit TempFile(const std::string& name, const std::string& text)
      : path(fs::temp_directory_path() / ("phonoscope-keys-test-" + std::to_string(::getpid()) + "-" + name)) {
    std::ofstream(path) << text;
  }
  ~TempFile() { fs::remove(path); }
  fs::path path;
};

}  // namespace

TEST(Keys, JsonRoundTripKeepsEverythingToAThousandth) {
  keys::KeySet set = sampleKeys();
  std::string text = keys::keysJsonText(set);
  expectSame(set, keys::keysFromJson(nlohmann::json::parse(text), "mem"), 0.5e-3 * std::sqrt(2.0) + 1e-9);
}

TEST(Keys, CsvRoundTripKeepsEverythingToAThousandth) {
  keys::KeySet set = sampleKeys();
  expectSame(set, keys::keysFromCsv(keys::keysCsvText(set), "mem"), 0.5e-3 * std::sqrt(2.0) + 1e-9);
}

TEST(Keys, ReadKeysFileTellsJsonFromCsv) {
  keys::KeySet set = sampleKeys();
  TempFile json("a.json", keys::keysJsonText(set)), csv("a.csv", keys::keysCsvText(set));
  expectSame(keys::readKeysFile(json.path.string()), keys::readKeysFile(csv.path.string()), 1e-9);
}

TEST(Keys, AliasesAreDerivedBothWays) {
  keys::MouthKey key;
  key.points["outer_0"] = {1, 2};
  key.points["lower_inner_mid"] = {3, 4};
  keys::deriveAliases(key);
  EXPECT_EQ(key.points.at("corner_r"), Eigen::Vector2d(1, 2));
  EXPECT_EQ(key.points.at("inner_6"), Eigen::Vector2d(3, 4));
  EXPECT_EQ(key.points.size(), 4u);
}

TEST(Keys, JsonWritesCanonicalNamesOnlyAndInNaturalOrder) {
  keys::KeySet set = sampleKeys();
  std::string text = keys::keysJsonText(set);
  EXPECT_EQ(text.find("\"corner_r\""), std::string::npos);  // written as outer_0
  size_t o2 = text.find("\"outer_2\""), o10 = text.find("\"outer_10\"");
  ASSERT_NE(o2, std::string::npos);
  EXPECT_LT(o2, o10);
  EXPECT_TRUE(keys::naturalLess("ref_eye_9", "ref_eye_10"));
  EXPECT_FALSE(keys::naturalLess("ref_eye_10", "ref_eye_9"));
  EXPECT_TRUE(keys::naturalLess("inner_7", "outer_0"));
  EXPECT_FALSE(keys::naturalLess("outer_3", "outer_3"));
}

TEST(Keys, HandEditedJsonIsReadAsItIs) {
  // An animator's file: two keys, a moved point, a deleted point, a key added by hand.
  std::string text = R"({"format": "phonoscope-keys", "version": 1, "fps": 24, "units": "px",
    "image_width": 640, "image_height": 480,
    "keys": [
      {"frame": 0, "points": {"corner_r": [100, 200], "corner_l": [150, 201]}},
      {"frame": 5, "time_s": 0.208333, "points": {"outer_0": [101, 200], "inner_2": [125, 195]},
       "reference": {"ref_eye_0": [90, 100]}}
    ]})";
  keys::KeySet set = keys::keysFromJson(nlohmann::json::parse(text), "edited.json");
  ASSERT_EQ(set.keys.size(), 2u);
  EXPECT_DOUBLE_EQ(set.keys[0].time_s, 0.0);
  EXPECT_EQ(set.keys[0].points.at("outer_6"), Eigen::Vector2d(150, 201));
  EXPECT_EQ(set.keys[1].points.at("upper_inner_mid"), Eigen::Vector2d(125, 195));
  EXPECT_EQ(set.keys[1].reference.at("ref_eye_0"), Eigen::Vector2d(90, 100));
  EXPECT_FALSE(set.keys[1].points.count("outer_6"));
}

TEST(Keys, MillimetreMeasuresNeedNoImageSize) {
  keys::KeySet set;
  set.units = "mm";
  set.image_width = set.image_height = 0;
  set.keys.push_back(keys::keyFromMeasures(0, 0, 41, 11));
  keys::KeySet back = keys::keysFromJson(nlohmann::json::parse(keys::keysJsonText(set)), "mm");
  EXPECT_EQ(back.units, "mm");
  EXPECT_EQ(back.image_width, 0);
  EXPECT_DOUBLE_EQ(*back.keys[0].width, 41);
}
