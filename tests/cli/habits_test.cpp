// The habits every subcommand shares, checked on the program as a user runs it: each
// check reads what the program wrote (standard output, the files) with its own reader.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <vector>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Result {
  int status = -1;
  std::string out, err;
};

class Habits : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("phonoscope_habits_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    write("tracks.json", tracksText());
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path path(const std::string& name) const { return dir_ / name; }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
  }
  std::string read(const std::string& name) const {
    std::ifstream in(path(name), std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  // Runs the program in the test's folder with `args`, standard input from `input` (a file
  // of the folder) when given; keeps standard output and error apart.
  Result run(const std::string& args, const std::string& input = "") const {
    const std::string command = "cd '" + dir_.string() + "' && " + PHONOSCOPE_CLI + " " + args +
                                (input.empty() ? " < /dev/null" : " < '" + input + "'") + " > stdout.bin 2> stderr.txt";
    const int status = std::system(command.c_str());
    Result r;
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read("stdout.bin");
    r.err = read("stderr.txt");
    fs::remove(path("stdout.bin"));
    fs::remove(path("stderr.txt"));
    return r;
  }

  // What the folder holds besides the inputs a test wrote.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  static std::string tracksText() {
    json jaw = json::array(), round = json::array();
    for (int f = 0; f < 20; ++f) jaw.push_back(0.3 * std::fabs(std::sin(0.4 * f))), round.push_back(f < 10 ? 0 : 0.6);
    return json{{"fps", 25}, {"frame_count", 20}, {"method", "phonetic"},
                {"tracks", {{"jaw", jaw}, {"orbicularis_oris", round}}}}.dump();
  }

  fs::path dir_;
};

// A second of 16-bit mono PCM at 16 kHz: a tone that starts and stops (accents to find).
void writeWav(const fs::path& p) {
  const int rate = 16000, n = rate;
  std::ofstream f(p, std::ios::binary);
  auto u32 = [&](std::uint32_t v) { f.write(reinterpret_cast<const char*>(&v), 4); };
  auto u16 = [&](std::uint16_t v) { f.write(reinterpret_cast<const char*>(&v), 2); };
  f << "RIFF";
  u32(36 + 2 * n);
  f << "WAVEfmt ";
  u32(16), u16(1), u16(1), u32(rate), u32(2 * rate), u16(2), u16(16);
  f << "data";
  u32(2 * n);
  for (int i = 0; i < n; ++i) {
    const double envelope = std::max(0.0, std::sin(2 * M_PI * 3 * i / rate));
    u16(std::uint16_t(std::int16_t(12000 * envelope * std::sin(2 * M_PI * 180 * i / rate))));
  }
}

TEST_F(Habits, StandardInputIsAnInput) {
  const Result fromFile = run("export tracks.json --format csv -o -");
  ASSERT_EQ(fromFile.status, 0) << fromFile.err;
  const Result piped = run("export - --format csv -o -", "tracks.json");
  ASSERT_EQ(piped.status, 0) << piped.err;
  EXPECT_EQ(piped.out, fromFile.out);
  EXPECT_EQ(piped.out.rfind("frame,time_s,jaw,orbicularis_oris\n", 0), 0u) << piped.out;

  write("broken.json", "{\"fps\": 25, \"frames\": [");
  const Result broken = run("export - --format csv -o out.csv", "broken.json");
  EXPECT_EQ(broken.status, 1);
  EXPECT_EQ(broken.err.rfind("phonoscope: error: standard input: ", 0), 0u) << broken.err;
  EXPECT_EQ(broken.err.find(".tmp"), std::string::npos) << broken.err;

  const Result twice = run("compare --reference - - ", "tracks.json");
  EXPECT_EQ(twice.status, 2) << twice.err;
  EXPECT_NE(twice.err.find("standard input can be read once"), std::string::npos) << twice.err;
}

TEST_F(Habits, StandardOutputForEveryOutput) {
  writeWav(path("tone.wav"));
  const Result sync = run("--quiet sync tone.wav -o -");
  ASSERT_EQ(sync.status, 0) << sync.err;
  EXPECT_EQ(json::parse(sync.out)["frame_count"], 25);
  EXPECT_FALSE(fs::exists(path("-")));

  const Result mesh = run("pose --set jaw=0.3 -o -");  // a writer that needs a path
  ASSERT_EQ(mesh.status, 0) << mesh.err;
  EXPECT_NE(mesh.out.find("\nv "), std::string::npos);
  EXPECT_NE(mesh.out.find("\nf "), std::string::npos);

  const Result both = run("pose --set jaw=0.3 -o - --keys-out -");
  EXPECT_EQ(both.status, 2) << both.err;
  EXPECT_EQ(entries(), (std::vector<std::string>{"tone.wav", "tracks.json"}));
}

TEST_F(Habits, AFolderOutputTakesTheDefaultName) {
  fs::create_directories(path("out"));
  ASSERT_EQ(run("export tracks.json --format moho -o out/").status, 0);
  EXPECT_EQ(read("out/tracks.dat").rfind("MohoSwitch1\n", 0), 0u);
  writeWav(path("tone.wav"));
  ASSERT_EQ(run("--quiet analyse tone.wav -o out/ --format tsv").status, 0);
  EXPECT_EQ(read("out/tone.tsv").rfind("time_s\tframe", 0), 0u) << read("out/tone.tsv");
  ASSERT_EQ(run("--quiet sync tone.wav --recognizer none -o out/").status, 0);
  EXPECT_EQ(json::parse(read("out/tone.tracks.json"))["method"], "audio");
}

TEST_F(Habits, ExportTakesTheFormatFromTheExtension) {
  ASSERT_EQ(run("export tracks.json -o cues.dat").status, 0);
  EXPECT_EQ(read("cues.dat").rfind("MohoSwitch1\n", 0), 0u);
  ASSERT_EQ(run("export tracks.json -o cues.rhubarb.tsv").status, 0);
  EXPECT_EQ(read("cues.rhubarb.tsv").rfind("0.00\t", 0), 0u) << read("cues.rhubarb.tsv");
  ASSERT_EQ(run("export tracks.json -o table.tsv").status, 0);
  EXPECT_EQ(read("table.tsv").rfind("frame\ttime_s\tjaw", 0), 0u);
  ASSERT_EQ(run("export tracks.json -o face.glb").status, 0);
  EXPECT_EQ(read("face.glb").substr(0, 4), "glTF");
  const Result unknown = run("export tracks.json -o face.fbx");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find("--format"), std::string::npos) << unknown.err;
}

TEST_F(Habits, AMistypedSubcommandGetsTheClosestAndAmericanSpellingsWork) {
  for (const auto& [typed, meant] : std::vector<std::pair<std::string, std::string>>{
           {"analize", "analyse"}, {"exprot", "export"}, {"rendr", "render"}, {"compair", "compare"}}) {
    const Result r = run("--quiet " + typed + " tracks.json");
    EXPECT_EQ(r.status, 2) << typed;
    EXPECT_NE(r.err.find("did you mean '" + meant + "'"), std::string::npos) << typed << ": " << r.err;
  }
  const Result far = run("xylophone");
  EXPECT_EQ(far.status, 2);
  EXPECT_EQ(far.err.find("did you mean"), std::string::npos) << far.err;
  EXPECT_NE(far.err.find("not a subcommand"), std::string::npos) << far.err;

  writeWav(path("tone.wav"));
  const Result american = run("--quiet analyze tone.wav -o -");
  ASSERT_EQ(american.status, 0) << american.err;
  EXPECT_EQ(american.out, run("--quiet analyse tone.wav -o -").out);
  EXPECT_NE(run("trace --help").out.find("--no-stabilize"), std::string::npos);
}

// Each command's steps as JSON lines on standard error: the stage named, from 0 up to 1.
std::vector<double> progressSteps(const Result& r, const std::string& stage) {
  std::istringstream lines(r.err);
  std::vector<double> steps;
  for (std::string line; std::getline(lines, line);) {
    const json step = json::parse(line);  // every line is one JSON object
    EXPECT_EQ(step["stage"], stage) << line;
    steps.push_back(step["fraction"].get<double>());
  }
  return steps;
}

TEST_F(Habits, ProgressAsJsonLines) {
  const Result r = run("--progress json export tracks.json -o face.glb");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<double> glb = progressSteps(r, "export gltf");
  ASSERT_GT(glb.size(), 2u);
  EXPECT_EQ(std::adjacent_find(glb.begin(), glb.end(), std::greater_equal<>()), glb.end()) << "strictly increasing";
  EXPECT_EQ(glb.front(), 0.0);
  EXPECT_EQ(glb.back(), 1.0);

  writeWav(path("tone.wav"));
  const Result s = run("--progress json --quiet sync tone.wav --recognizer none -o tone.json");  // --quiet keeps the lines
  ASSERT_EQ(s.status, 0) << s.err;
  const std::vector<double> sync = progressSteps(s, "sync");
  EXPECT_EQ(sync, (std::vector<double>{0.0, 0.1, 0.95, 1.0})) << "begun, sound read, synced, written";
  write("bad.dat", "MohoSwitch1\n1 X\n4 grin\n");  // fails after the sound is read
  const Result failed = run("--progress json sync tone.wav --phonemes bad.dat -o x.json");
  EXPECT_EQ(failed.status, 1);
  EXPECT_NE(failed.err.find("\"fraction\":0.1"), std::string::npos) << failed.err;
  EXPECT_EQ(failed.err.find("\"fraction\":1"), std::string::npos) << "no last step when it fails: " << failed.err;
}

TEST_F(Habits, MessagesNeverNameATemporary) {
  // A render whose sound ffmpeg cannot mux fails after its temporary exists.
  write("noise.wav", "RIFF....WAVEnot really");
  const Result r = run("--quiet render tracks.json --size 64x48 --audio noise.wav -o clip.mp4");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err.find(".tmp"), std::string::npos) << r.err;
  EXPECT_EQ(entries(), (std::vector<std::string>{"noise.wav", "tracks.json"}));
}

}  // namespace
