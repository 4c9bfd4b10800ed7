// phonoscope compare against a reference whose mouth is known: keys made by
// `phonoscope pose --keys-out` with a jaw that opens and closes, frame by frame.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kFrames = 16;

double jawAt(int frame) { return 0.3 * std::max(0.0, std::sin(2 * M_PI * frame / 8.0)); }

int run(const std::string& args) {
  return std::system((std::string(PHONOSCOPE_CLI) + " --quiet --force " + args + " 2>/dev/null").c_str());
}

json readJson(const fs::path& path) {
  std::ifstream in(path);
  return json::parse(in);
}

void writeTracks(const fs::path& path, int shift) {
  json jaw = json::array();
  for (int f = 0; f < kFrames; ++f) jaw.push_back(jawAt(f - shift));
  std::ofstream(path) << json{{"fps", 25}, {"frame_count", kFrames}, {"method", "fitted"},
                              {"tracks", {{"jaw", jaw}}}}.dump();
}

class CompareCli : public testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("phonoscope_compare_cli_" + std::to_string(::getpid()));
  void SetUp() override {
    fs::create_directories(dir);
    json reference;
    for (int f = 0; f < kFrames; ++f) {
      fs::path key = dir / ("key" + std::to_string(f) + ".json");
      ASSERT_EQ(run("pose --set jaw=" + std::to_string(jawAt(f)) + " --keys-out " + key.string()), 0);
      json one = readJson(key);
      one["keys"][0]["frame"] = f;
      one["keys"][0]["time_s"] = f / 25.0;
      if (f == 0) reference = one, reference["keys"] = json::array();
      reference["keys"].push_back(one["keys"][0]);
    }
    std::ofstream(dir / "reference.json") << reference.dump();
    writeTracks(dir / "exact.json", 0);
    writeTracks(dir / "late.json", 2);
  }
  void TearDown() override { fs::remove_all(dir); }
};

}  // namespace

TEST_F(CompareCli, ScoresAnExactSyncPerfectlyAndFindsTheLagOfALateOne) {
  ASSERT_EQ(run("compare --reference " + (dir / "reference.json").string() + " " + (dir / "exact.json").string() +
                " " + (dir / "late.json").string() + " --names exact,late -o " + (dir / "report.json").string() +
                " --plot " + (dir / "plot.png").string() + " > /dev/null"),
            0);
  json report = readJson(dir / "report.json");
  ASSERT_EQ(report["syncs"].size(), 2u);
  const json& exact = report["syncs"][0];
  const json& late = report["syncs"][1];
  EXPECT_EQ(exact["name"], "exact");
  EXPECT_GT(exact["opening_r"].get<double>(), 0.99);
  EXPECT_LT(exact["opening_error_pct"].get<double>(), 1.0);
  EXPECT_LT(exact["width_error_pct"].get<double>(), 1.0);
  EXPECT_EQ(exact["best_lag_frames"], 0);
  EXPECT_NEAR(exact["over_articulation"].get<double>(), 1.0, 0.05);
  EXPECT_EQ(late["best_lag_frames"], 2);
  EXPECT_LT(late["opening_r"].get<double>(), exact["opening_r"].get<double>());
  EXPECT_GT(fs::file_size(dir / "plot.png"), 1000u);
}

TEST_F(CompareCli, RefusesTracksAtAnotherFrameRateAndMismatchedNames) {
  json tracks = readJson(dir / "exact.json");
  tracks["fps"] = 24;
  std::ofstream(dir / "at24.json") << tracks.dump();
  EXPECT_NE(run("compare --reference " + (dir / "reference.json").string() + " " + (dir / "at24.json").string()), 0);
  EXPECT_EQ(run("compare --reference " + (dir / "reference.json").string() + " " + (dir / "exact.json").string() +
                " --names a,b") >> 8,
            2);
}

// A cue file as a candidate: Rhubarb's cues of the reference's openings (D where the jaw
// is open, X where closed), synced here at the reference's rate, follow the actor (within
// the frame the sync's keys lead by); the same cues as Moho switch data score the same.
TEST_F(CompareCli, CueFilesAreSyncedIntoCandidates) {
  json cues = json::array();
  std::string moho = "MohoSwitch1\n";
  char last = 0;
  for (int f = 0; f < kFrames; ++f) {
    const char shape = jawAt(f) > 0.1 ? 'D' : 'X';
    if (shape != last) {
      cues.push_back({{"start", f / 25.0}, {"end", (f + 1) / 25.0}, {"value", std::string(1, shape)}});
      moho += std::to_string(f + 1) + " " + shape + "\n";
    }
    cues.back()["end"] = (f + 1) / 25.0;
    last = shape;
  }
  std::ofstream(dir / "cues.json") << json{{"mouthCues", cues}}.dump();
  std::ofstream(dir / "cues.dat") << moho;
  ASSERT_EQ(run("compare --reference " + (dir / "reference.json").string() + " " + (dir / "cues.json").string() + " " +
                (dir / "cues.dat").string() + " -o " + (dir / "cues-report.json").string() + " > /dev/null"),
            0);
  json report = readJson(dir / "cues-report.json");
  ASSERT_EQ(report["syncs"].size(), 2u);
  EXPECT_EQ(report["syncs"][0]["name"], (dir / "cues.json").string());
  EXPECT_GT(report["syncs"][0]["best_lag_r"].get<double>(), 0.9) << report["syncs"][0].dump();
  EXPECT_LE(std::abs(report["syncs"][0]["best_lag_frames"].get<int>()), 1) << report["syncs"][0].dump();
  EXPECT_EQ(report["syncs"][0]["opening_r"], report["syncs"][1]["opening_r"]);
}
