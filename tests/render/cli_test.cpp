// The render command end to end: clips checked with ffprobe, PNG frames, a machine with no
// display, the OSMesa fallback, and bad input (clear message, exit status, nothing left
// behind, existing outputs kept unless --force).
#include "probe.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

using namespace phonoscope::render;
namespace fs = std::filesystem;

namespace {

struct CliRun {
  int status = -1;
  std::string output;  // standard output and error
};

// The phonoscope program with `args`, with no display in its environment.
CliRun runCli(const std::string& args, const std::string& environment = "") {
  CliRun r;
  r.output = test::shell("env -u DISPLAY -u WAYLAND_DISPLAY " + environment + " " +
                             test::shellQuoted(PHONOSCOPE_CLI) + " --quiet " + args + " 2>&1",
                         &r.status);
  return r;
}

fs::path freshFolder(const std::string& name) {
  fs::path folder = test::tempPath(name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

void writeText(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

// Ten frames at 25 fps opening the jaw, in the simple per-frame shape.
std::string openingTracks(const fs::path& folder) {
  std::string frames;
  for (int i = 0; i < 10; ++i)
    frames += std::string(i ? "," : "") + "{\"jaw\":" + std::to_string(i / 9.0) + ",\"orbicularis_oris\":0.1}";
  fs::path path = folder / "tracks.json";
  writeText(path, "{\"fps\":25,\"frames\":[" + frames + "]}");
  return path.string();
}

// Files in `folder` other than those named.
std::vector<std::string> strays(const fs::path& folder, const std::vector<std::string>& expected) {
  std::vector<std::string> found;
  for (const auto& entry : fs::directory_iterator(folder)) {
    std::string name = entry.path().filename().string();
    if (std::find(expected.begin(), expected.end(), name) == expected.end()) found.push_back(name);
  }
  return found;
}

}  // namespace

TEST(RenderCommand, ClipWithSoundOnAMachineWithNoDisplay) {
  fs::path folder = freshFolder("cli_clip");
  std::string tracks = openingTracks(folder);
  std::string wav = test::sineWav("cli_clip.wav", 0.7);
  fs::path out = folder / "clip.mp4";
  CliRun r = runCli("render " + tracks + " --audio " + wav + " --size 160x120 --view split -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  test::StreamInfo video, audio;
  test::probe(out.string(), video, audio);
  EXPECT_EQ(video.frames, 18);  // ceil(0.7 s * 25 fps): the tracks' last frame is held
  EXPECT_EQ(video.frame_rate, "25/1");
  EXPECT_EQ(video.width, 160);
  EXPECT_EQ(video.height, 120);
  ASSERT_TRUE(audio.present);
  EXPECT_NEAR(audio.duration_s, 0.7, 0.03);
  EXPECT_EQ(strays(folder, {"tracks.json", "clip.mp4"}), std::vector<std::string>{});
}

// The lip-reading options: half speed with the sound stretched, and a caption.
TEST(RenderCommand, SlowMotionWithStretchedSoundAndCaption) {
  fs::path folder = freshFolder("cli_slow");
  std::string tracks = openingTracks(folder);
  std::string wav = test::sineWav("cli_slow.wav", 0.4);
  fs::path out = folder / "slow.mp4";
  CliRun r = runCli("render " + tracks + " --audio " + wav +
                    " --speed 0.5 --slow-sound --caption 'a e i' --view mouth --size 96x72 -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  test::StreamInfo video, audio;
  test::probe(out.string(), video, audio);
  EXPECT_EQ(video.frames, 20);  // ceil(0.4 s * 25 fps / 0.5)
  ASSERT_TRUE(audio.present);
  EXPECT_NEAR(audio.duration_s, 0.8, 0.04);
}

TEST(RenderCommand, PngFramesFromSpeechMapTracksAtAnotherRate) {
  fs::path folder = freshFolder("cli_frames");
  fs::path tracks = folder / "tracks.json";
  writeText(tracks, R"({"fps":25,"frame_count":5,"method":"phonetic","tracks":{"jaw":[0,0.25,0.5,0.75,1]}})");
  fs::path frames = folder / "frames";
  CliRun r = runCli("render " + tracks.string() + " --fps 50 --size 64x48 --view mouth -o " + frames.string() + "/");
  ASSERT_EQ(r.status, 0) << r.output;
  int count = 0;
  for (const auto& entry : fs::directory_iterator(frames)) count += entry.path().extension() == ".png";
  EXPECT_EQ(count, 10);  // 5 frames at 25 fps last 0.2 s: 10 frames at 50 fps
  EXPECT_TRUE(fs::exists(frames / "000009.png"));
}

// --identity and --variation: the same seeds give the same bytes, other seeds other
// frames, and seed 0 is the clip without them.
TEST(RenderCommand, IdentityAndVariationSeedsGiveTheirOwnReproducibleFrames) {
  fs::path folder = freshFolder("seeds");
  const std::string tracks = openingTracks(folder);
  const auto frames = [&](const std::string& name, const std::string& seeds) {
    fs::create_directories(folder / name);
    CliRun r = runCli("render " + tracks + " --size 160x120 -o " + (folder / name).string() + "/ " + seeds);
    EXPECT_EQ(r.status, 0) << r.output;
    std::ifstream in(folder / name / "000009.png", std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string plain = frames("plain", ""), zero = frames("zero", "--identity 0 --variation 0");
  const std::string a = frames("a", "--identity 11 --variation 4"), again = frames("again", "--identity 11 --variation 4");
  const std::string face = frames("face", "--identity 12"), varied = frames("varied", "--variation 5");
  ASSERT_FALSE(plain.empty());
  EXPECT_EQ(zero, plain);
  EXPECT_EQ(again, a);
  EXPECT_NE(a, plain);
  EXPECT_NE(face, plain);
  EXPECT_NE(varied, plain);
  EXPECT_NE(face, a);
}

TEST(RenderCommand, FallsBackToOSMesaWhenEglCannotStart) {
  fs::path folder = freshFolder("cli_osmesa");
  std::string tracks = openingTracks(folder);
  std::string noEgl = "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json";
  CliRun r = runCli("render " + tracks + " --size 64x48 -o " + (folder / "f").string() + "/", noEgl);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(fs::exists(folder / "f" / "000009.png"), true);
  // Asked for EGL only, the failure is reported and nothing is written.
  r = runCli("render " + tracks + " --backend egl --size 64x48 -o " + (folder / "g").string() + "/", noEgl);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("EGL"), std::string::npos) << r.output;
  EXPECT_EQ(strays(folder, {"tracks.json", "f"}), std::vector<std::string>{});
}

TEST(RenderCommand, BadInputGivesAClearMessageAndLeavesNothingBehind) {
  fs::path folder = freshFolder("cli_bad");
  std::string tracks = openingTracks(folder);
  std::string out = (folder / "clip.mp4").string();
  struct Case {
    std::string args;
    int status;
    std::string message;
  };
  writeText(folder / "broken.json", "{\"fps\":25,\"frames\":[");
  writeText(folder / "unknown.json", R"({"fps":25,"frames":[{"jaw":0.2,"nose_wiggle":1}]})");
  writeText(folder / "noise.wav", "this is not a sound");
  std::string missing = (folder / "missing.json").string();
  std::vector<Case> cases{
      {"render " + missing + " -o " + out, 1, missing + ": tracks file not found"},
      {"render " + folder.string() + " -o " + out, 1, folder.string() + ": tracks file is not a file"},
      {"render " + (folder / "broken.json").string() + " -o " + out, 1, "broken.json: not a JSON tracks file"},
      {"render " + (folder / "unknown.json").string() + " -o " + out, 1, "unknown.json: frame 0: "},
      {"render " + tracks + " --audio " + (folder / "none.wav").string() + " -o " + out, 1,
       "none.wav: audio file not found"},
      {"render " + tracks + " --audio " + (folder / "noise.wav").string() + " -o " + out, 1,
       "noise.wav: not a readable audio file"},
      {"render " + tracks + " --view back -o " + out, 2, "unknown view 'back'"},
      {"render " + tracks + " --size 0x0 -o " + out, 2, "--size: '0x0'"},
      {"render " + tracks + " --size 641x480 -o " + out, 2, "even width and height"},
      {"render " + tracks + " -o " + (folder / "clip.avi").string(), 2, ".mp4, .mov or .mkv"},
  };
  for (const Case& c : cases) {
    CliRun r = runCli(c.args);
    EXPECT_EQ(r.status, c.status) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "one line: " << r.output;
  }
  EXPECT_EQ(strays(folder, {"tracks.json", "broken.json", "unknown.json", "noise.wav"}),
            std::vector<std::string>{});
}

TEST(RenderCommand, KeepsAnExistingOutputUnlessForced) {
  fs::path folder = freshFolder("cli_force");
  std::string tracks = openingTracks(folder);
  fs::path out = folder / "clip.mp4";
  writeText(out, "keep me");
  CliRun r = runCli("render " + tracks + " --size 64x48 -o " + out.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("output exists"), std::string::npos) << r.output;
  EXPECT_EQ(fs::file_size(out), 7u);
  r = runCli("--force render " + tracks + " --size 64x48 -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  test::StreamInfo video, audio;
  test::probe(out.string(), video, audio);
  EXPECT_EQ(video.frames, 10);
  EXPECT_FALSE(audio.present);
}

namespace {

int pngCount(const fs::path& folder) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(folder)) count += entry.path().extension() == ".png";
  return count;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

// --force on a folder output replaces what Phonoscope wrote there and nothing else: the
// current folder, the parent folder and a folder of the user's keep every other file.
TEST(RenderCommand, ForceOnAFolderOutputReplacesOnlyWhatPhonoscopeWrote) {
  fs::path folder = freshFolder("cli_force_folder");
  std::string tracks = openingTracks(folder);  // 10 frames
  fs::path frames = folder / "frames";
  fs::create_directories(frames / "notes");
  writeText(frames / "mine.txt", "the user's");
  writeText(frames / "notes" / "a.txt", "the user's too");

  CliRun r = runCli("render " + tracks + " --size 64x48 -o " + frames.string() + "/");
  EXPECT_EQ(r.status, 1) << r.output;  // not empty, not forced
  EXPECT_NE(r.output.find("not empty"), std::string::npos) << r.output;
  EXPECT_EQ(pngCount(frames), 0);

  r = runCli("--force render " + tracks + " --size 64x48 -o " + frames.string() + "/");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(pngCount(frames), 10);
  EXPECT_EQ(readText(frames / "mine.txt"), "the user's");
  EXPECT_EQ(readText(frames / "notes" / "a.txt"), "the user's too");

  // A shorter clip over it: its own old frames go, the user's files stay.
  writeText(folder / "short.json", R"({"fps":25,"frames":[{"jaw":0.1},{"jaw":0.2},{"jaw":0.3}]})");
  r = runCli("--force render " + (folder / "short.json").string() + " --size 64x48 -o " + frames.string() + "/");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(pngCount(frames), 3);
  EXPECT_EQ(readText(frames / "mine.txt"), "the user's");
  EXPECT_EQ(strays(frames, {"000000.png", "000001.png", "000002.png", "mine.txt", "notes", ".phonoscope-output"}),
            std::vector<std::string>{});
}

TEST(RenderCommand, ForceNeverReplacesAFileItDidNotWrite) {
  fs::path folder = freshFolder("cli_force_foreign");
  std::string tracks = openingTracks(folder);
  fs::path frames = folder / "frames";
  fs::create_directories(frames);
  writeText(frames / "000003.png", "a picture of the user's");
  CliRun r = runCli("--force render " + tracks + " --size 64x48 -o " + frames.string() + "/");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("000003.png: not written by Phonoscope"), std::string::npos) << r.output;
  EXPECT_EQ(strays(frames, {"000003.png"}), std::vector<std::string>{});
  EXPECT_EQ(readText(frames / "000003.png"), "a picture of the user's");
}

// `-o ./` and `-o ../` with --force: the frames join the folder, nothing else goes.
TEST(RenderCommand, ForceIntoTheCurrentAndParentFolderKeepsTheirFiles) {
  fs::path folder = freshFolder("cli_force_here");
  std::string tracks = openingTracks(folder);
  fs::create_directories(folder / "sub");
  writeText(folder / "sub" / "keep.txt", "keep");
  for (const char* target : {"./", "../"}) {
    int status = -1;
    test::shell("cd " + test::shellQuoted((folder / "sub").string()) + " && " + test::shellQuoted(PHONOSCOPE_CLI) +
                    " --quiet --force render " + tracks + " --size 64x48 -o " + target + " 2>&1",
                &status);
    EXPECT_EQ(status, 0) << target;
  }
  EXPECT_EQ(readText(folder / "sub" / "keep.txt"), "keep");
  EXPECT_EQ(readText(folder / "tracks.json").empty(), false);
  EXPECT_EQ(pngCount(folder / "sub"), 10);
  EXPECT_EQ(pngCount(folder), 10);
}

// A temporary left by a killed run (its process gone) is removed by the next output there.
TEST(RenderCommand, RemovesStaleTemporariesOfKilledRuns) {
  fs::path folder = freshFolder("cli_stale");
  std::string tracks = openingTracks(folder);
  const std::string stale = ".clip.tmp" + std::to_string(4194000) + ".AbCdEf";  // no such process
  fs::create_directories(folder / stale);
  writeText(folder / stale / "clip.mp4", "half a clip");
  CliRun r = runCli("render " + tracks + " --size 64x48 -o " + (folder / "clip.mp4").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(strays(folder, {"tracks.json", "clip.mp4"}), std::vector<std::string>{});
}
