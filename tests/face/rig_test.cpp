// The rig as data: JSON round trip, clear errors on malformed files, confluence order
// independence, and placing the rig on a face of other proportions.
#include "face/measurements.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>

using namespace phonoscope::face;

namespace {

Pose samplePose() {
  return {{"jaw", 0.3}, {"orbicularis_oris", 0.4}, {"zygomatic_major_l", 0.6},
          {"risorius_r", 0.5}, {"depressor_anguli_r", 0.2}};
}

void expectSameMouth(const MouthMeasures& a, const MouthMeasures& b, double tolerance) {
  for (const auto& [name, p] : a.points) EXPECT_LT((p - b.points.at(name)).norm(), tolerance) << name;
}

}  // namespace

TEST(Rig, JsonRoundTripKeepsTheBehaviour) {
  Rig rig = defaultRig();
  Rig back = rigFromJson(rigToJson(rig), "memory");
  expectSameMouth(measureMouth(MouthModel(rig), samplePose()),
                  measureMouth(MouthModel(back), samplePose()), 1e-9);
  EXPECT_EQ(rig.parameters(), back.parameters());
}

TEST(Rig, MalformedFilesSayWhatAndWhere) {
  try {
    rigFromJson("{not json", "bad.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos);
  }
  std::string text = rigToJson(defaultRig());
  std::string broken = text;
  broken.replace(broken.find("\"zone_deg\""), 10, "\"zone_xxx\"");
  try {
    rigFromJson(broken, "rig.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    std::string what = e.what();
    EXPECT_NE(what.find("rig.json"), std::string::npos) << what;
    EXPECT_NE(what.find("linear[0].zone_deg"), std::string::npos) << what;
  }
  EXPECT_THROW(readRig("/nonexistent/rig.json"), std::runtime_error);
}

// A number past a double's range is nlohmann's out_of_range, not a parse_error: the reader
// let it escape (the fuzzer's crash), to end the program instead of refusing the file.
TEST(Rig, ANumberPastADoubleIsRefused) {
  std::string text = rigToJson(defaultRig());
  const std::size_t at = text.find("\"zone_deg\"");
  ASSERT_NE(at, std::string::npos);
  const std::size_t value = text.find(':', at) + 1;
  text.replace(value, text.find_first_of(",}", value) - value, " 1.1e999");
  try {
    rigFromJson(text, "huge.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "huge.json: not a JSON rig (a number past the range of a double)");
  }
}

// Values of the wrong type where the reader looks inside them (a lip control point that is
// a number, a muscle's parameter that is not a name, a protrusion that is not an object)
// are refused by name: nlohmann's own type_error escaped the reader (the fuzzer's crash).
TEST(Rig, AValueOfTheWrongTypeIsRefusedByName) {
  const std::string text = rigToJson(defaultRig());
  const auto refusal = [](const std::string& changed) {
    try {
      rigFromJson(changed, "typed.json");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  nlohmann::json j = nlohmann::json::parse(text);
  j["lips"]["control"][0] = 7;
  EXPECT_EQ(refusal(j.dump()), "typed.json: lips.control[0].position: expected [x, y, z]");
  j = nlohmann::json::parse(text);
  j["linear"][0]["parameter"] = 3;
  EXPECT_EQ(refusal(j.dump()), "typed.json: linear[0].parameter: missing string");
  j = nlohmann::json::parse(text);
  j["protrusion"] = 1;
  EXPECT_EQ(refusal(j.dump()), "typed.json: protrusion.gain: missing number");
  j = nlohmann::json::parse(text);
  j["linear"][0].erase("parameter");  // absent: the muscle's name
  EXPECT_EQ(refusal(j.dump()), "accepted");
}

TEST(Rig, ConfluenceDoesNotDependOnMuscleOrder) {
  Rig rig = defaultRig();
  Rig shuffled = rig;
  std::reverse(shuffled.linear.begin(), shuffled.linear.end());
  std::rotate(shuffled.linear.begin(), shuffled.linear.begin() + 3, shuffled.linear.end());
  // Parameter order follows the muscles; compare by name through poses.
  expectSameMouth(measureMouth(MouthModel(rig), samplePose()),
                  measureMouth(MouthModel(shuffled), samplePose()), 1e-9);
}

TEST(Rig, PlacedOnItsOwnLandmarksIsUnchanged) {
  Rig rig = defaultRig();
  Rig placed = placeRig(rig, rig.landmarks);
  expectSameMouth(measureMouth(MouthModel(rig), samplePose()),
                  measureMouth(MouthModel(placed), samplePose()), 1e-6);
}

TEST(Rig, PlacedOnABiggerFaceScalesTheMouth) {
  Rig rig = defaultRig();
  std::map<std::string, Vec3> target;
  for (const auto& [name, p] : rig.landmarks) target[name] = 1.1 * p + Vec3{3, -2, 5};
  Rig placed = placeRig(rig, target);
  MouthModel a(rig), b(placed);
  for (Pose pose : {Pose{}, samplePose(), Pose{{"jaw", 0.6}}}) {
    MouthMeasures ma = measureMouth(a, pose), mb = measureMouth(b, pose);
    EXPECT_NEAR(mb.width_mm, 1.1 * ma.width_mm, 1e-6);
    EXPECT_NEAR(mb.height_mm, 1.1 * ma.height_mm, 1e-6);
  }
  EXPECT_THROW(placeRig(rig, {{"chin", {0, 0, 0}}}), std::runtime_error);
  EXPECT_THROW(placeRig(rig, {{"no_such_landmark", {0, 0, 0}}}), std::runtime_error);
}
