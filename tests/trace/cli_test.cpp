// `phonoscope trace` end to end: outputs, review sheets, edited keys, refusals.
#include "grid.h"

#include <opencv2/imgcodecs.hpp>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
namespace keys = phonoscope::keys;

namespace {

struct CliRun {
  int status;
  std::string err;
};

// Runs the phonoscope binary with `args` (shell words), quiet, in a fresh folder.
CliRun runCli(const std::string& args) {
  fs::path err = fs::temp_directory_path() / ("phonoscope-cli-err-" + std::to_string(::getpid()));
  std::string cmd = std::string("'") + PHONOSCOPE_CLI + "' --quiet " + args + " 2> '" + err.string() + "' > /dev/null";
  int raw = std::system(cmd.c_str());
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  fs::remove(err);
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, text.str()};
}

struct Folder {
  Folder() : path(fs::temp_directory_path() / ("phonoscope-cli-" + std::to_string(::getpid()))) {
    fs::create_directories(path);
  }
  ~Folder() { fs::remove_all(path); }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
  fs::path path;
};

}  // namespace

TEST(TraceCli, EveryFiveFramesWithAReviewSheet) {
  SKIP_WITHOUT_GRID();
  Folder dir;
  CliRun r = runCli("trace '" + grid::clip("pwij3p") + "' --every 5 -o '" + (dir / "keys.json") + "' --review '" +
                     (dir / "sheet.png") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  keys::KeySet keys = keys::readKeysFile(dir / "keys.json");
  ASSERT_EQ(keys.keys.size(), 16u);  // 0, 5, ..., 70 and the last frame, 74
  EXPECT_EQ(keys.keys[1].frame, 5);
  EXPECT_EQ(keys.keys.back().frame, 74);
  EXPECT_EQ(keys.keys[0].points.size(), 27u);  // 20 lip points, the jaw, 6 aliases
  EXPECT_EQ(keys.keys[0].reference.size(), 21u);
  cv::Mat sheet = cv::imread(dir / "sheet.png");
  ASSERT_FALSE(sheet.empty());
  EXPECT_EQ(sheet.cols, 8 * 162 + 2);  // 8 columns of 160 px cells
  EXPECT_EQ(sheet.rows, 2 * 122 + 2);  // 16 keys: 2 rows of 120 px
}

TEST(TraceCli, AtAccentsByDefaultAsCsvAndEditedKeysReviewed) {
  SKIP_WITHOUT_GRID();
  Folder dir;
  CliRun r = runCli("trace '" + grid::clip("bbaf2n") + "' -o '" + (dir / "keys.csv") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  keys::KeySet keys = keys::readKeysFile(dir / "keys.csv");
  EXPECT_GE(keys.keys.size(), 75u / 8);
  EXPECT_LE(keys.keys.size(), 75u / 3);
  // The animator drops all keys but three and moves a point; the sheet shows those keys.
  keys.keys.resize(3);
  keys.keys[1].points["inner_2"] += Eigen::Vector2d(0, 3);
  keys.keys[1].points["upper_inner_mid"] = keys.keys[1].points["inner_2"];
  std::ofstream(dir / "edited.json") << keys::keysJsonText(keys);
  r = runCli("trace '" + grid::clip("bbaf2n") + "' --review-keys '" + (dir / "edited.json") + "' --review '" +
                 (dir / "edited.png") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  cv::Mat sheet = cv::imread(dir / "edited.png");
  EXPECT_EQ(sheet.cols, 3 * 162 + 2);
  EXPECT_EQ(sheet.rows, 122 + 2);
}

TEST(TraceCli, BadInputFailsAndWritesNothing) {
  SKIP_WITHOUT_GRID();
  Folder dir;
  std::string out = dir / "keys.json";
  CliRun r = runCli("trace '" + grid::clip("bbaf2n") + "' --all-frames --landmark-model /nonexistent.dat -o '" + out + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("libdlib-data"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(fs::is_empty(dir.path));  // no temporary left behind either

  std::ofstream(dir / "empty.mpg");
  r = runCli("trace '" + (dir / "empty.mpg") + "' --all-frames -o '" + out + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("zero-length video"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));

  std::ofstream(out) << "keep me";
  r = runCli("trace '" + grid::clip("bbaf2n") + "' --all-frames -o '" + out + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("output exists"), std::string::npos) << r.err;
  std::ifstream kept(out);
  std::string text;
  std::getline(kept, text);
  EXPECT_EQ(text, "keep me");

  r = runCli("trace '" + grid::clip("bbaf2n") + "' --every 0");
  EXPECT_EQ(r.status, 2);
  r = runCli("trace '" + grid::clip("bbaf2n") + "' --every 3 --all-frames");
  EXPECT_EQ(r.status, 2);
}
