// The pipeline end to end, through the phonoscope program. On the GRID clips (../shared;
// skipped, saying so, when absent): the muscle-fitted sync from keys at the accents and the
// phonetic sync from the transcript, scored against the mouth traced on every frame
// (issue targets: fitted r >= 0.85 and closures >= 80 %, phonetic r >= 0.5 with its lag
// within a frame, fitted better), and the audio-visual offset found within a frame of
// none. Then `run` and `demo`, with their clips probed.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const fs::path kGrid = fs::path(PHONOSCOPE_SHARED_DIR) / "corpora" / "grid";

int phonoscope(const std::string& args) {
  return std::system((std::string(PHONOSCOPE_CLI) + " --quiet " + args + " >/dev/null 2>&1").c_str());
}

std::string output(const std::string& command) {
  std::string text;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  char buffer[256];
  while (pipe && fgets(buffer, sizeof buffer, pipe.get())) text += buffer;
  return text;
}

json readJson(const fs::path& path) {
  std::ifstream in(path);
  return json::parse(in);
}

struct Probe {
  int frames = 0, width = 0, height = 0;
  double fps = 0, audio_s = 0;
  bool audio = false;
};

Probe probe(const fs::path& clip) {
  json j = json::parse(output("ffprobe -v error -count_frames -show_entries stream=codec_type,width,height,"
                              "nb_read_frames,r_frame_rate,duration -of json '" + clip.string() + "'"));
  Probe p;
  for (const json& s : j["streams"]) {
    if (s["codec_type"] == "video") {
      p.frames = std::stoi(s["nb_read_frames"].get<std::string>());
      p.width = s["width"], p.height = s["height"];
      int num = 0, den = 1;
      std::sscanf(s["r_frame_rate"].get<std::string>().c_str(), "%d/%d", &num, &den);
      p.fps = double(num) / den;
    } else if (s["codec_type"] == "audio") {
      p.audio = true;
      p.audio_s = std::stod(s["duration"].get<std::string>());
    }
  }
  return p;
}

// Duration of a file's first audio stream.
double soundDuration(const fs::path& file) {
  return std::stod(output("ffprobe -v error -select_streams a:0 -show_entries stream=duration -of csv=p=0 '" +
                          file.string() + "'"));
}

// Frames at 25 fps of the sound as decoded (the samples there are, which for MPEG audio
// run past the stream's stated duration: GRID's 2.95 s stream decodes to 2.98 s).
int decodedFrames(const fs::path& file) {
  const std::string bytes =
      output("ffmpeg -nostdin -v error -i '" + file.string() + "' -vn -ac 1 -ar 16000 -f s16le - | wc -c");
  return int(std::ceil(std::stod(bytes) / 2 / 16000 * 25 - 1e-6));
}

class Folder : public testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() /
                 ("phonoscope_pipeline_" + std::to_string(::getpid()) + "_" +
                  testing::UnitTest::GetInstance()->current_test_info()->name());
  void SetUp() override {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string at(const char* name) const { return "'" + (dir / name).string() + "'"; }
};

struct GridClip {
  const char* name;
  const char* sentence;
};
const GridClip kClips[] = {{"bbaf2n", "bin blue at f two now"},
                           {"lbax4n", "lay blue at x four now"},
                           {"pwij3p", "place white in j three please"},
                           {"sbwe5n", "set blue with e five now"},
                           {"swiz3n", "set white in z three now"}};

void PrintTo(const GridClip& clip, std::ostream* out) { *out << clip.name; }

class GridSync : public Folder, public testing::WithParamInterface<GridClip> {};

TEST_P(GridSync, FittedFromAccentKeysBeatsPhoneticAgainstTheTracedMouth) {
  const GridClip clip = GetParam();
  const fs::path video = kGrid / (std::string(clip.name) + ".mpg");
  if (!fs::exists(video)) GTEST_SKIP() << "GRID clips absent: " << kGrid;
  const std::string v = "'" + video.string() + "'", text = std::string("\"") + clip.sentence + "\"";
  ASSERT_EQ(phonoscope("trace " + v + " --all-frames -o " + at("reference.json")), 0);
  ASSERT_EQ(phonoscope("trace " + v + " --at-accents -o " + at("keys.json")), 0);
  // GRID's sound and picture are in sync: the estimated offset must say so.
  const std::string sync = output(std::string(PHONOSCOPE_CLI) + " sync " + v + " --keys " + at("keys.json") +
                                  " -o " + at("fitted.json") + " 2>&1");
  int offset = 99;
  const auto where = sync.find("audio-visual offset: video ");
  ASSERT_NE(where, std::string::npos) << sync;
  std::sscanf(sync.c_str() + where, "audio-visual offset: video %d", &offset);
  EXPECT_LE(std::abs(offset), 1) << sync;
  ASSERT_EQ(phonoscope("sync " + v + " --transcript " + text + " -o " + at("phonetic.json")), 0);
  ASSERT_EQ(phonoscope("compare --reference " + at("reference.json") + " " + at("fitted.json") + " " +
                       at("phonetic.json") + " --names fitted,phonetic --audio " + v + " --transcript " + text +
                       " -o " + at("report.json")),
            0);
  const json keys = readJson(dir / "keys.json"), reference = readJson(dir / "reference.json");
  EXPECT_LT(keys["keys"].size(), 0.35 * reference["keys"].size()) << "keys at the accents, not every frame";
  const json report = readJson(dir / "report.json");
  const json& fitted = report["syncs"][0];
  const json& phonetic = report["syncs"][1];
  std::printf("%s: fitted r %.3f closures %s, phonetic r %.3f lag %d; opening error %.2f vs %.2f %%\n", clip.name,
              fitted["opening_r"].get<double>(), fitted["closure_hit_rate"].dump().c_str(),
              phonetic["opening_r"].get<double>(), phonetic["best_lag_frames"].get<int>(),
              fitted["opening_error_pct"].get<double>(), phonetic["opening_error_pct"].get<double>());
  EXPECT_GE(fitted["opening_r"].get<double>(), 0.85);
  if (fitted["closures"].get<int>() > 0) {
    EXPECT_GE(fitted["closure_hit_rate"].get<double>(), 0.8);
  }
  EXPECT_GE(phonetic["opening_r"].get<double>(), 0.5);
  EXPECT_LE(std::abs(phonetic["best_lag_frames"].get<int>()), 1);
  // The thesis' finding: the fitted sync follows the actor better, and the report says by how much.
  EXPECT_GT(fitted["opening_r"].get<double>(), phonetic["opening_r"].get<double>());
  EXPECT_LT(fitted["opening_error_pct"].get<double>(), phonetic["opening_error_pct"].get<double>());
  EXPECT_LT(fitted["width_error_pct"].get<double>(), phonetic["width_error_pct"].get<double>());
  const json& difference = report["differences"][0];
  EXPECT_EQ(difference["sync"], "fitted");
  EXPECT_NEAR(difference["opening_r_gain"].get<double>(),
              fitted["opening_r"].get<double>() - phonetic["opening_r"].get<double>(), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Grid, GridSync, testing::ValuesIn(kClips),
                         [](const testing::TestParamInfo<GridClip>& info) { return std::string(info.param.name); });

// compare --video: the actor's video next to each sync, frame for frame, with the sound.
TEST_F(Folder, SideBySideVideoHasTheSourceAndEachSync) {
  const fs::path video = kGrid / "bbaf2n.mpg";
  if (!fs::exists(video)) GTEST_SKIP() << "GRID clips absent: " << kGrid;
  const std::string v = "'" + video.string() + "'";
  ASSERT_EQ(phonoscope("trace " + v + " --all-frames -o " + at("reference.json")), 0);
  ASSERT_EQ(phonoscope("sync " + v + " --transcript 'bin blue at f two now' -o " + at("phonetic.json")), 0);
  ASSERT_EQ(phonoscope("sync " + v + " -o " + at("audio.json")), 0);
  ASSERT_EQ(phonoscope("compare --reference " + at("reference.json") + " " + at("phonetic.json") + " " +
                       at("audio.json") + " --video " + at("side.mp4") + " --source " + v),
            0);
  Probe p = probe(dir / "side.mp4");
  EXPECT_EQ(p.height, 360);
  EXPECT_EQ(p.width, 3 * 450) << "three panels at the source's 360 x 288 aspect";
  EXPECT_EQ(p.frames, decodedFrames(video));
  ASSERT_TRUE(p.audio);
  EXPECT_NEAR(p.audio_s, soundDuration(video), 0.05);
  // The mouth view crops the actor to the mouth, at the panels' 5:4.
  ASSERT_EQ(phonoscope("compare --reference " + at("reference.json") + " " + at("phonetic.json") +
                       " --view mouth --video " + at("mouth.mp4") + " --source " + v),
            0);
  Probe mouth = probe(dir / "mouth.mp4");
  EXPECT_EQ(mouth.height, 360);
  EXPECT_NEAR(mouth.width, 2 * 450, 2 * 4);
  EXPECT_NE(phonoscope("compare --reference " + at("reference.json") + " " + at("phonetic.json") + " --video " +
                       at("side.mp4") + " --source " + v),
            0)
      << "an existing video is kept without --force";
  EXPECT_NE(phonoscope("compare --reference " + at("reference.json") + " " + at("phonetic.json") + " --video " +
                       at("other.mp4")),
            0)
      << "--video needs --source";
  EXPECT_FALSE(fs::exists(dir / "other.mp4"));
}

// run from a transcript: a sound track espeak-ng speaks, to a clip of its length.
TEST_F(Folder, RunFromATranscriptMakesAClipOfTheSoundsLength) {
  ASSERT_EQ(std::system(("espeak-ng -v en-us -w " + at("line.wav") + " 'Bob moves the blue map.'").c_str()), 0);
  ASSERT_EQ(phonoscope("run " + at("line.wav") + " --transcript 'Bob moves the blue map.' --size 320x240 -o " +
                       at("clip.mp4") + " --tracks-out " + at("tracks.json")),
            0);
  Probe p = probe(dir / "clip.mp4");
  EXPECT_EQ(p.width, 320);
  EXPECT_EQ(p.frames, int(std::ceil(soundDuration(dir / "line.wav") * 25 - 1e-6)));
  EXPECT_TRUE(p.audio);
  const json tracks = readJson(dir / "tracks.json");
  EXPECT_EQ(tracks["method"], "phonetic");
  EXPECT_EQ(tracks["frame_count"].get<int>(), p.frames);
  const auto before = fs::last_write_time(dir / "clip.mp4");
  EXPECT_NE(phonoscope("run " + at("line.wav") + " --transcript 'Bob moves the blue map.' -o " + at("clip.mp4")), 0);
  EXPECT_EQ(fs::last_write_time(dir / "clip.mp4"), before) << "an existing clip is kept without --force";
  EXPECT_NE(phonoscope("run " + at("missing.wav") + " --transcript 'hello' -o " + at("none.mp4")), 0);
  EXPECT_FALSE(fs::exists(dir / "none.mp4"));
}

// run from the actor's video: trace at the accents, fit, sync, render.
TEST_F(Folder, RunFromTheActorsVideoIsTheFittedSync) {
  const fs::path video = kGrid / "sbwe5n.mpg";
  if (!fs::exists(video)) GTEST_SKIP() << "GRID clips absent: " << kGrid;
  const std::string v = "'" + video.string() + "'";
  ASSERT_EQ(phonoscope("run " + v + " --video " + v + " -o " + at("clip.mp4") + " --tracks-out " + at("tracks.json")),
            0);
  Probe p = probe(dir / "clip.mp4");
  EXPECT_EQ(p.frames, decodedFrames(video));
  EXPECT_EQ(p.frames, 75) << "as many as the video's own frames";
  EXPECT_TRUE(p.audio);
  EXPECT_EQ(readJson(dir / "tracks.json")["method"], "fitted");
  EXPECT_EQ(readJson(dir / "tracks.json")["frame_count"], p.frames) << "the sync and the clip count frames alike";
}

TEST_F(Folder, RunFromTheActorsVideoAtAnotherFrameRate) {
  const fs::path video = kGrid / "sbwe5n.mpg";
  if (!fs::exists(video)) GTEST_SKIP() << "GRID clips absent: " << kGrid;
  const std::string v = "'" + video.string() + "'";
  ASSERT_EQ(phonoscope("run " + v + " --video " + v + " --fps 30 -o " + at("clip30.mp4") + " --tracks-out " +
                       at("tracks30.json")),
            0);
  const auto tracks = readJson(dir / "tracks30.json");
  EXPECT_EQ(tracks["fps"], 30);
  EXPECT_EQ(tracks["frame_count"], 90) << "3 s at 30 fps";
  EXPECT_EQ(probe(dir / "clip30.mp4").frames, 90);
  for (int key : tracks["key_frames"]) EXPECT_LT(key, 90);
}

// demo: the dialogue it speaks, synced both ways, compared and rendered.
TEST_F(Folder, DemoComparesItsDialoguesSyncs) {
  ASSERT_EQ(phonoscope("demo -o " + at("demo/")), 0);
  const json report = readJson(dir / "demo" / "comparison.json");
  ASSERT_EQ(report["syncs"].size(), 2u);
  EXPECT_GT(report["syncs"][0]["opening_r"].get<double>(), report["syncs"][1]["opening_r"].get<double>())
      << "fitted keys of the actor beat phonetic keys";
  EXPECT_GT(report["syncs"][1]["over_articulation"].get<double>(), 1) << "plain phonetic keys over-articulate";
  EXPECT_GT(report["bilabial_frames"].size(), 4u) << "Bob, please move my blue map: b p m b m";
  EXPECT_TRUE(fs::exists(dir / "demo" / "comparison.png"));
  Probe p = probe(dir / "demo" / "dialogue.mp4");
  EXPECT_TRUE(p.audio);
  EXPECT_EQ(p.frames, int(std::ceil(soundDuration(dir / "demo" / "dialogue.wav") * 25 - 1e-6)));
  EXPECT_NE(phonoscope("demo -o " + at("demo/")), 0) << "an existing folder is kept without --force";
  std::ofstream(dir / "demo" / "notes.txt") << "the user's";
  ASSERT_EQ(phonoscope("--force demo -o " + at("demo/")), 0);
  EXPECT_TRUE(fs::exists(dir / "demo" / "notes.txt")) << "--force replaces only what the demo wrote";
  EXPECT_TRUE(fs::exists(dir / "demo" / "dialogue.mp4"));
}

}  // namespace
