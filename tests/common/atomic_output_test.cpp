// Outputs written atomically: nothing at the target until commit, an existing output kept
// unless forced, temporaries private and cleaned, links replaced rather than followed.
#include "common/atomic_output.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sys/stat.h>

using namespace phonoscope::common;
namespace fs = std::filesystem;

namespace {

struct Folder {
  fs::path path = fs::temp_directory_path() / ("phonoscope_atomic_" + std::to_string(::getpid()) + "_" +
                                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
  Folder() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Folder() { fs::remove_all(path); }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(path)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
};

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST(AtomicOutput, NothingAppearsUntilCommit) {
  Folder f;
  {
    AtomicOutput out(f.path / "a.json", false);
    out.write("{}");
    EXPECT_FALSE(fs::exists(f.path / "a.json"));
    struct stat s;
    ASSERT_EQ(::stat(out.temporary().parent_path().c_str(), &s), 0);
    EXPECT_EQ(s.st_mode & 0777, 0700u) << "the temporary's folder is private";
    out.commit();
  }
  EXPECT_EQ(read(f.path / "a.json"), "{}");
  EXPECT_EQ(f.names(), std::vector<std::string>{"a.json"});
}

TEST(AtomicOutput, AnUncommittedOutputLeavesNothing) {
  Folder f;
  {
    AtomicOutput out(f.path / "a.mp4", false);
    out.write("half");
  }
  EXPECT_TRUE(f.names().empty());
}

TEST(AtomicOutput, AnExistingOutputIsKeptUnlessForced) {
  Folder f;
  std::ofstream(f.path / "a.txt") << "mine";
  EXPECT_THROW(AtomicOutput(f.path / "a.txt", false), std::runtime_error);
  writeOutputFile((f.path / "a.txt").string(), "new", true);
  EXPECT_EQ(read(f.path / "a.txt"), "new");
}

TEST(AtomicOutput, ALinkAtTheTargetIsReplacedNotFollowed) {
  Folder f;
  std::ofstream(f.path / "precious") << "keep";
  fs::create_symlink(f.path / "precious", f.path / "out.txt");
  writeOutputFile((f.path / "out.txt").string(), "written", true);
  EXPECT_EQ(read(f.path / "precious"), "keep");
  EXPECT_FALSE(fs::is_symlink(f.path / "out.txt"));
  EXPECT_EQ(read(f.path / "out.txt"), "written");
}

TEST(AtomicOutput, AFileOutputNeverReplacesAFolder) {
  Folder f;
  fs::create_directories(f.path / "out.mp4");
  EXPECT_THROW(AtomicOutput(f.path / "out.mp4", true), std::runtime_error);
}

TEST(AtomicOutput, AFolderOutputListsWhatItWrote) {
  Folder f;
  {
    AtomicOutput out(f.path.string() + "/frames/", false);
    std::ofstream(out.temporary() / "000000.png") << "png";
    out.commit();
  }
  EXPECT_EQ(read(f.path / "frames" / kOutputManifest), "000000.png\n");
}

TEST(AtomicOutput, StaleTemporariesOfDeadProcessesGo) {
  Folder f;
  fs::create_directories(f.path / ".a.tmp4194000.XyZ123");
  fs::create_directories(f.path / (".a.tmp" + std::to_string(::getpid()) + ".Live00"));  // this process's
  writeOutputFile((f.path / "a.json").string(), "{}", false);
  EXPECT_EQ(f.names(), (std::vector<std::string>{".a.tmp" + std::to_string(::getpid()) + ".Live00", "a.json"}));
}

// What a killed child left, whatever its output's name; others' temporaries and files stay.
TEST(AtomicOutput, TheTemporariesOfOneProcessGoTogether) {
  Folder f;
  for (const char* name : {".0001.tmp4194001.AbCdEf", ".0001.json.tmp4194001.Gh1234", ".0002.tmp4194002.AbCdEf",
                           "tmp4194001.AbCdEf", ".0003.tmp41940011.AbCdEf"})
    fs::create_directories(f.path / name);
  std::ofstream(f.path / "0004.json") << "{}";
  removeTemporariesOf(f.path, 4194001);
  EXPECT_EQ(f.names(), (std::vector<std::string>{".0002.tmp4194002.AbCdEf", ".0003.tmp41940011.AbCdEf", "0004.json",
                                                 "tmp4194001.AbCdEf"}));
}
