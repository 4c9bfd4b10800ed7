// Bad keys: each gives one clear error naming the file, the key and the problem.
#include "keys/keys.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <unistd.h>

namespace fs = std::filesystem;
namespace keys = phonoscope::keys;

namespace {

// The error message of reading `text` as a keys file, or "" when it was accepted.
std::string errorOf(const std::string& text, const std::string& extension = ".json") {
  fs::path path = fs::temp_directory_path() / ("phonoscope-bad-keys-" + std::to_string(::getpid()) + extension);
  std::ofstream(path) << text;
  std::string message;
  try {
    keys::readKeysFile(path.string());
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  fs::remove(path);
  EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << "names the file: " << message;
  return message;
}

std::string json(const std::string& keys, const std::string& header = R"("fps": 25, "image_width": 360, "image_height": 288)") {
  return R"({"format": "phonoscope-keys", "version": 1, )" + header + R"(, "keys": [)" + keys + "]}";
}

const char* kGood = R"({"frame": 0, "points": {"outer_0": [1, 2]}})";

}  // namespace

TEST(BadKeys, TheGoodBaseIsAccepted) {
  fs::path path = fs::temp_directory_path() / "phonoscope-good-keys.json";
  std::ofstream(path) << json(kGood);
  EXPECT_EQ(keys::readKeysFile(path.string()).keys.size(), 1u);
  fs::remove(path);
}

TEST(BadKeys, NonFiniteCoordinates) {
  // JSON has no NaN; an overflowing number reads as infinite or fails to parse.
  std::string e = errorOf(json(R"({"frame": 0, "points": {"outer_0": [1e999, 2]}})"));
  EXPECT_TRUE(e.find("key 0 (frame 0): point outer_0 has a non-finite coordinate") != std::string::npos ||
              e.find("not valid JSON") != std::string::npos)
      << e;
  e = errorOf("# fps: 25\n# image_width: 360\n# image_height: 288\nframe,outer_0_x,outer_0_y\n0,1,2\n4,nan,2\n", ".csv");
  EXPECT_NE(e.find("key 1 (frame 4): point outer_0 has a non-finite coordinate"), std::string::npos) << e;
  e = errorOf("# fps: 25\n# units: mm\nframe,width,height\n0,40,inf\n", ".csv");
  EXPECT_NE(e.find("key 0 (frame 0): height inf is not a size in 0..1000000"), std::string::npos) << e;
}

// Finite but absurd: the fit would be fed them and report a null residual.
TEST(BadKeys, CoordinatesAndFramesPastTheLimits) {
  std::string e = errorOf(json(R"({"frame": 0, "points": {"outer_0": [1e308, 2]}})"));
  EXPECT_NE(e.find("key 0 (frame 0): point outer_0 has a coordinate past +-1000000, the limit of a key coordinate"),
            std::string::npos)
      << e;
  e = errorOf(json(R"({"frame": 0, "reference": {"ref_nose": [3, -2e6]}})"));
  EXPECT_NE(e.find("reference point ref_nose has a coordinate past +-1000000"), std::string::npos) << e;
  e = errorOf(json(R"({"frame": 5000000000, "points": {"outer_0": [1, 2]}})"));
  EXPECT_NE(e.find("key 0: needs a whole \"frame\" in 0..999999"), std::string::npos) << e;
  e = errorOf("# fps: 25\n# image_width: 1e300\n# image_height: 288\nframe,outer_0_x,outer_0_y\n0,1,2\n", ".csv");
  EXPECT_NE(e.find("# image_width: '1e300' is not a whole number in 1..1000000"), std::string::npos) << e;
  e = errorOf("# fps: 25\n# units: mm\nframe,width\n2000000,40\n", ".csv");
  EXPECT_NE(e.find("key 0 (frame 2000000): frame past 999999, the limit of keys"), std::string::npos) << e;
  e = errorOf("# fps: 25\n# source: a\xff\n# units: mm\nframe,width\n0,40\n", ".csv");
  EXPECT_NE(e.find(": not UTF-8 text"), std::string::npos) << e;
}

TEST(BadKeys, NonFiniteInMemoryIsRefusedOnWriting) {
  keys::KeySet set;
  set.image_width = 360, set.image_height = 288;
  set.keys.push_back(keys::keyFromDlib68(2, 0.08, {{62, {std::numeric_limits<double>::quiet_NaN(), 1}}}));
  try {
    keys::keysJsonText(set);
    FAIL() << "NaN written";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("key 0 (frame 2): point inner_2 has a non-finite coordinate"),
              std::string::npos) << e.what();
  }
}

TEST(BadKeys, OutOfOrderAndDuplicateFrames) {
  std::string e = errorOf(json(std::string(kGood) + R"(, {"frame": 5, "points": {"outer_0": [1, 2]}},
                                                         {"frame": 3, "points": {"outer_0": [1, 2]}})"));
  EXPECT_NE(e.find("key 2 (frame 3): out of order: after frame 5 of key 1"), std::string::npos) << e;
  e = errorOf(json(std::string(kGood) + ", " + kGood));
  EXPECT_NE(e.find("key 1 (frame 0): duplicates the frame of key 0"), std::string::npos) << e;
}

TEST(BadKeys, ImageSizeOfZero) {
  std::string e = errorOf(json(kGood, R"("fps": 25, "image_width": 0, "image_height": 288)"));
  EXPECT_NE(e.find("image size must be positive"), std::string::npos) << e;
  e = errorOf(json(kGood, R"("fps": 25)"));  // pixels need an image size
  EXPECT_NE(e.find("image size must be positive, got 0x0"), std::string::npos) << e;
  e = errorOf("# fps: 25\n# image_width: 0\n# image_height: 0\nframe,outer_0_x,outer_0_y\n0,1,2\n", ".csv");
  EXPECT_NE(e.find("# image_width: '0' is not a whole number in 1..1000000"), std::string::npos) << e;
}

TEST(BadKeys, WrongFormat) {
  EXPECT_NE(errorOf("").find("empty file"), std::string::npos);
  EXPECT_NE(errorOf("{\"frames\": []}").find("not a phonoscope keys file"), std::string::npos);
  EXPECT_NE(errorOf("{\"format\": \"phonoscope-keys\", ").find("not valid JSON"), std::string::npos);
  EXPECT_NE(errorOf("\x89PNG\r\n\x1a\n binary").find("not a keys file"), std::string::npos);
  EXPECT_NE(errorOf(json(R"({"frame": 0, "point": {}})")).find("key 0 (frame 0): unknown field \"point\""),
            std::string::npos);
  EXPECT_NE(errorOf(json(R"({"frame": 1.5})")).find("key 0: needs a whole \"frame\" in 0..999999"), std::string::npos);
  EXPECT_NE(errorOf(json(R"({"frame": 0, "points": {"outer_12": [1, 2]}})")).find("unknown point name 'outer_12'"),
            std::string::npos);
  EXPECT_NE(errorOf(json(R"({"frame": 0, "points": {"outer_1": [1]}})")).find("point outer_1 is not [x, y]"),
            std::string::npos);
  EXPECT_NE(errorOf(json(R"({"frame": 0, "reference": {"nose": [1, 2]}})")).find("must be named ref_*"),
            std::string::npos);
  EXPECT_NE(errorOf(json(R"({"frame": 0, "points": {"outer_0": [1, 2], "corner_r": [3, 2]}})"))
                .find("corner_r disagrees with outer_0"),
            std::string::npos);
  EXPECT_NE(errorOf(json(R"({"frame": 2, "time_s": 1.0, "points": {"outer_0": [1, 2]}})")).find("does not match frame 2"),
            std::string::npos);
  EXPECT_NE(errorOf(json(R"({"frame": 0})")).find("has no points and no measures"), std::string::npos);
  EXPECT_NE(errorOf("frame,outer_0_x\n0,1\n", ".csv").find("no frame rate"), std::string::npos);
  EXPECT_NE(errorOf("# fps: 25\n# units: mm\nframe,outer_0_x\n0,1\n", ".csv").find("needs both outer_0_x and outer_0_y"),
            std::string::npos);
  EXPECT_NE(errorOf("# fps: 25\n# units: mm\nframe,lips\n0,1\n", ".csv").find("unknown column 'lips'"), std::string::npos);
  EXPECT_NE(errorOf("# fps: 25\n# units: mm\nframe,width\n0,1,2\n", ".csv").find("line 4: 3 cells, the header has 2"),
            std::string::npos);
  EXPECT_NE(errorOf("# fps: 25\n# units: mm\nframe,width\n0,wide\n", ".csv").find("'wide' is not a number"),
            std::string::npos);
}

TEST(BadKeys, MissingFile) {
  try {
    keys::readKeysFile("/nonexistent/keys.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/keys.json: keys file not found");
  }
}
