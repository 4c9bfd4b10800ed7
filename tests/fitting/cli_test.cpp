// phonoscope fit end to end: keys files in, fit files out; bad input and usage.
#include "fitting/fit.h"
#include "synthetic.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace phonoscope::fitting {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  int status;
  std::string err;
};

class FitCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("phonoscope_fit_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  Outcome run(const std::string& args) const {
    const std::string err = path("stderr.txt");
    int status = std::system((std::string(PHONOSCOPE_CLI) + " " + args + " > " + path("stdout.txt") + " 2> " + err).c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read(err)};
  }

  static std::string read(const std::string& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  void write(const std::string& file, const std::string& text) const { std::ofstream(path(file)) << text; }

  fs::path dir_;
};

const face::MouthModel& model() {
  static const face::MouthModel m(face::defaultRig());
  return m;
}

TEST_F(FitCli, FitsAKeysFileAndRefusesToOverwrite) {
  std::mt19937 rng(30);
  synthetic::KeyOptions options;
  options.references = synthetic::References::kAnonymous;  // through the neutral key
  keys::KeySet keys = synthetic::keySet(model(), {{}, {{"jaw", 0.4}, {"orbicularis_oris", 0.2}}, {{"jaw", 0.1}}}, options, rng);
  write("take.keys.json", keys::keysJsonText(keys));
  Outcome r = run("fit " + path("take.keys.json") + " -o " + path("take.fit.json") + " --smooth 1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("fit: 3 keys, residual median"), std::string::npos) << r.err;
  nlohmann::json fit = nlohmann::json::parse(read(path("take.fit.json")));
  ASSERT_EQ(fit["keys"].size(), 3u);
  EXPECT_EQ(fit["neutral_frame"], 0);
  EXPECT_NEAR(fit["keys"][1]["tensions"]["jaw"].get<double>(), 0.4, 0.05);
  for (const auto& k : fit["keys"]) {
    EXPECT_TRUE(k["converged"].get<bool>());
    EXPECT_LT(k["residual_pct"].get<double>(), 1.0);
  }
  r = run("fit " + path("take.keys.json") + " -o " + path("take.fit.json"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("take.fit.json: output exists (use --force to overwrite)"), std::string::npos) << r.err;
  EXPECT_EQ(run("--force fit " + path("take.keys.json") + " -o " + path("take.fit.json")).status, 0);
}

TEST_F(FitCli, BareMeasuresFromACsv) {
  write("fromkin.csv", "# fps: 25\nframe,width_mm,height_mm\n0,41,11\n10,16,4\n");
  Outcome r = run("-q fit " + path("fromkin.csv") + " -o -");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "") << "quiet";
  nlohmann::json fit = nlohmann::json::parse(read(path("stdout.txt")));
  EXPECT_EQ(fit["mapping"], "measures");
  EXPECT_LT(fit["summary"]["worst_residual_pct"].get<double>(), 1.0);
}

TEST_F(FitCli, BadInputIsOneLineNamingTheFile) {
  write("wrong.json", "{\"format\": \"something-else\"}");
  Outcome r = run("fit " + path("wrong.json") + " -o " + path("out.json"));
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err.find("phonoscope: error: " + path("wrong.json") + ": "), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(path("out.json"))) << "nothing half-written";

  r = run("fit " + path("missing.keys.json"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("missing.keys.json: keys file not found"), std::string::npos) << r.err;

  std::mt19937 rng(31);
  synthetic::KeyOptions open;
  open.references = synthetic::References::kNone;
  write("open.keys.json", keys::keysJsonText(synthetic::keySet(model(), {{{"jaw", 0.6}}}, open, rng)));
  r = run("fit " + path("open.keys.json") + " -o " + path("out.json"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("open.keys.json: no neutral (closed-mouth) key"), std::string::npos) << r.err;
  r = run("fit " + path("open.keys.json") + " -o " + path("out.json") + " --neutral 0");
  EXPECT_EQ(r.status, 0) << "a named neutral key is taken as it is: " << r.err;
}

TEST_F(FitCli, BadUsageExitsTwo) {
  write("k.csv", "# fps: 25\nframe,width_mm,height_mm\n0,41,11\n");
  EXPECT_EQ(run("fit " + path("k.csv") + " --smooth -1").status, 2);
  EXPECT_EQ(run("fit").status, 2);
  EXPECT_EQ(run("fit " + path("k.csv") + " --image-size 360by288").status, 2);
}

// The round trip through the command line: `phonoscope pose --keys-out` from a
// random tension set, 0.5 px noise added, fitted back by `phonoscope fit`.
TEST_F(FitCli, PoseKeysOutRoundTrip) {
  if (run("pose --help").status != 0) GTEST_SKIP() << "phonoscope pose is not built";
  std::mt19937 rng(32);
  for (int trial = 0; trial < 3; ++trial) {
    face::Pose pose = synthetic::randomPose(rng);
    std::string sets;
    for (const auto& [name, t] : pose) sets += " --set " + name + "=" + std::to_string(t);
    const std::string keyFile = path("pose" + std::to_string(trial) + ".keys.json");
    Outcome r = run("pose" + sets + " --keys-out " + keyFile);
    ASSERT_EQ(r.status, 0) << r.err;
    keys::KeySet keys = keys::readKeysFile(keyFile);
    std::normal_distribution<double> noise(0, 0.5);
    for (keys::MouthKey& key : keys.keys) {
      for (auto* group : {&key.points, &key.reference})
        for (auto& [name, p] : *group) p += Eigen::Vector2d(noise(rng), noise(rng));
      for (const auto& [alias, canonical] : keys::pointAliases()) key.points.erase(alias);
      keys::deriveAliases(key);
    }
    write("noisy.keys.json", keys::keysJsonText(keys));
    r = run("--force fit " + path("noisy.keys.json") + " -o " + path("noisy.fit.json"));
    ASSERT_EQ(r.status, 0) << r.err;
    nlohmann::json k = nlohmann::json::parse(read(path("noisy.fit.json")))["keys"][0];
    EXPECT_TRUE(k["converged"].get<bool>());
    EXPECT_LT(k["residual_pct"].get<double>(), 1.0);
    EXPECT_NEAR(k["tensions"]["jaw"].get<double>(), pose["jaw"], 0.05);
    EXPECT_NEAR(k["tensions"]["orbicularis_oris"].get<double>(), pose["orbicularis_oris"], 0.05);
  }
}

// The files pose writes for others to read: the rig in use, and its key as CSV as well as JSON.
TEST_F(FitCli, PoseWritesItsRigAndCsvKeys) {
  ASSERT_EQ(run("pose --rig-out " + path("rig.json")).status, 0);
  EXPECT_EQ(face::rigToJson(face::readRig(path("rig.json"))), face::rigToJson(face::defaultRig()));
  ASSERT_EQ(run("pose --set jaw=0.3 --keys-out " + path("open.csv")).status, 0);
  ASSERT_EQ(run("pose --set jaw=0.3 --keys-out " + path("open.json")).status, 0);
  EXPECT_NE(read(path("open.csv")).find(','), std::string::npos);
  const keys::KeySet csv = keys::readKeysFile(path("open.csv")), json = keys::readKeysFile(path("open.json"));
  ASSERT_EQ(csv.keys.size(), 1u);
  ASSERT_EQ(json.keys.size(), 1u);
  ASSERT_EQ(csv.keys[0].points.size(), json.keys[0].points.size());
  for (const auto& [name, p] : json.keys[0].points) {
    ASSERT_TRUE(csv.keys[0].points.count(name)) << name;
    EXPECT_LT((csv.keys[0].points.at(name) - p).norm(), 1e-3) << name;
  }
}

}  // namespace
}  // namespace phonoscope::fitting
