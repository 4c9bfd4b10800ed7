// The sync subcommand end to end: phonetic (timing file, transcript), fitted and audio-only
// paths, and the bad inputs that must fail with a clear message and write nothing.
#include "common/frames.h"
#include "recognition/align.h"
#include "speechmap/speechmap.h"

#include <gtest/gtest.h>

#include <array>
#include <map>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace sm = phonoscope::speechmap;
namespace fs = std::filesystem;
namespace recognition = phonoscope::recognition;

namespace {

struct CliRun {
  int status;
  std::string err;
};

fs::path scratch() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("phonoscope_sync_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

CliRun sync(const std::string& arguments) {
  const fs::path err = scratch() / "stderr.txt";
  const std::string command = std::string("'") + PHONOSCOPE_CLI + "' sync " + arguments + " 2> '" +
                              err.string() + "' < /dev/null";
  const int raw = std::system(command.c_str());
  std::ifstream in(err);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, text};
}

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

// A 16-bit mono WAV: a voiced-like buzz where `loud` says, near silence elsewhere.
std::string writeWav(const std::string& name, double seconds, double rate,
                     const std::vector<std::pair<double, double>>& loud) {
  const std::uint32_t n = std::uint32_t(seconds * rate);
  std::vector<std::int16_t> pcm(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const double t = i / rate;
    bool on = false;
    for (auto [a, b] : loud) on = on || (t >= a && t < b);
    const double buzz = std::sin(2 * M_PI * 120 * t) + 0.5 * std::sin(2 * M_PI * 700 * t) +
                        0.3 * std::sin(2 * M_PI * 1200 * t);
    pcm[i] = std::int16_t((on ? 8000.0 * buzz : 0.0) + ((i * 7919u) % 41) - 20.0);
  }
  std::string data(reinterpret_cast<const char*>(pcm.data()), pcm.size() * 2);
  auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  auto u16 = [](std::uint16_t v) { return std::string(reinterpret_cast<const char*>(&v), 2); };
  const std::uint32_t r = std::uint32_t(rate);
  return write(name, "RIFF" + u32(36 + std::uint32_t(data.size())) + "WAVEfmt " + u32(16) + u16(1) +
                         u16(1) + u32(r) + u32(2 * r) + u16(2) + u16(16) + "data" +
                         u32(std::uint32_t(data.size())) + data);
}

std::string wav2s() { return writeWav("two.wav", 2.0, 16000, {{0.30, 0.62}, {1.00, 1.40}}); }

std::string out(const std::string& name) {
  fs::remove(scratch() / name);
  return (scratch() / name).string();
}

const char* kPhones = "0.30 0.40 B\n0.40 0.60 AA1\n0.60 0.62 M\n1.00 1.10 UW1\n1.10 1.40 IY1\n";

}  // namespace

TEST(SyncCli, PhonemeFileGivesPhoneticTracks) {
  const std::string tracksPath = out("p.json"), sheetPath = out("p.tsv"), phasesPath = out("p.phases");
  CliRun r = sync(wav2s() + " --phonemes " + write("p.tsv.in", kPhones) + " -o " + tracksPath +
               " --sheet " + sheetPath + " --phases " + phasesPath);
  ASSERT_EQ(r.status, 0) << r.err;
  sm::FrameTracks t = sm::readFrameTracks(tracksPath);
  EXPECT_EQ(t.method, "phonetic");
  EXPECT_EQ(t.fps, 25.0);
  EXPECT_EQ(t.frame_count, 50);
  const auto& table = sm::defaultVisemeTable();
  ASSERT_EQ(t.tracks.size(), table.parameters.size());
  // AA1 centre 0.50 s -> frame 12.5 - 1 lead -> 12 (lround 11.5 = 12)
  EXPECT_NEAR(t.tracks["jaw"][12], table.preset("open").at("jaw"), 1e-6);
  EXPECT_EQ(t.tracks["jaw"][7], 0.0) << "B closes the mouth";
  ASSERT_EQ(t.visemes.size(), 50u) << "a viseme class per frame";
  EXPECT_EQ(t.visemes[8], "closed") << "B spans frames 7.5-10";
  EXPECT_EQ(t.visemes[12], "open") << "AA";
  EXPECT_EQ(t.visemes[45], "rest") << "after the last phone";
  // The phase file describes the same motion.
  sm::PhaseSet phases = sm::readPhaseFile(phasesPath);
  for (int f = 0; f < t.frame_count; ++f)
    EXPECT_NEAR(phases.at("jaw").evaluate(f), t.tracks["jaw"][f], 1e-6) << f;
  std::ifstream sheet(sheetPath);
  int lines = 0;
  for (std::string line; std::getline(sheet, line);) ++lines;
  EXPECT_EQ(lines, 51);
}

// What Rhubarb, Moho and Papagayo write, as --phonemes: one sequence of shapes (X A D F X,
// 0.2 s each, at 25 fps) in each tool's form syncs to the same tracks as its Rhubarb JSON,
// and the tracks name the sound they were synced to.
TEST(SyncCli, OtherToolsCuesAreTimingFiles) {
  const std::map<std::string, std::string> files = {
      {"cues.json", R"({"mouthCues":[{"start":0,"end":0.2,"value":"X"},{"start":0.2,"end":0.4,"value":"A"},
                        {"start":0.4,"end":0.6,"value":"D"},{"start":0.6,"end":0.8,"value":"F"},
                        {"start":0.8,"end":1.0,"value":"X"}]})"},
      {"cues.tsv", "0.00\tX\n0.20\tA\n0.40\tD\n0.60\tF\n0.80\tX\n1.00\tX\n"},
      {"cues.xml", "<rhubarbResult><mouthCues><mouthCue start=\"0.20\" end=\"0.40\">A</mouthCue>"
                   "<mouthCue start=\"0.40\" end=\"0.60\">D</mouthCue><mouthCue start=\"0.60\" end=\"0.80\">F"
                   "</mouthCue></mouthCues></rhubarbResult>"},
      {"cues.dat", "MohoSwitch1\n1 rest\n6 MBP\n11 AI\n16 U\n21 rest\n26 rest\n"},
      {"cues.pgo", "lipsync version 1\nsound.wav\n25\n50\n1\n\tVoice 1\n\tmap you\n\t1\n\t\tmap you\n\t\t5\n"
                   "\t\t19\n\t\t2\n\t\t\tmap 5 14 2\n\t\t\t\t5 MBP\n\t\t\t\t10 AI\n\t\t\tyou 15 19 1\n"
                   "\t\t\t\t15 U\n"}};
  std::map<std::string, sm::FrameTracks> tracks;
  for (const auto& [name, text] : files) {
    const std::string o = out(name + ".tracks.json");
    CliRun r = sync(wav2s() + " --phonemes " + write(name, text) + " -o " + o);
    ASSERT_EQ(r.status, 0) << name << ": " << r.err;
    tracks[name] = sm::readFrameTracks(o);
  }
  for (const auto& [name, t] : tracks) {
    EXPECT_EQ(t.tracks, tracks["cues.json"].tracks) << name;
    EXPECT_EQ(t.visemes, tracks["cues.json"].visemes) << name;
    EXPECT_EQ(t.sound_file, (scratch() / "two.wav").string()) << name;
  }
  EXPECT_EQ(tracks["cues.json"].visemes[9], "closed");
  CliRun bad = sync(wav2s() + " --phonemes " + write("bad.dat", "MohoSwitch1\n1 X\n4 grin\n") + " -o " + out("bad.json"));
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("bad.dat:3: unknown mouth shape 'grin'"), std::string::npos) << bad.err;
}

TEST(SyncCli, OptionsChangeTheTracks) {
  const std::string phones = write("p2.tsv", kPhones);
  const std::string plain = out("plain.json"), half = out("half.json"), custom = out("custom.json");
  ASSERT_EQ(sync(wav2s() + " --phonemes " + phones + " -o " + plain).status, 0);
  ASSERT_EQ(sync(wav2s() + " --phonemes " + phones + " --articulation 0.5 --fps 30 -o " + half).status, 0);
  sm::FrameTracks a = sm::readFrameTracks(plain), b = sm::readFrameTracks(half);
  EXPECT_EQ(b.frame_count, 60);
  double maxA = 0, maxB = 0;
  for (double v : a.tracks["jaw"]) maxA = std::max(maxA, v);
  for (double v : b.tracks["jaw"]) maxB = std::max(maxB, v);
  EXPECT_NEAR(maxB, 0.5 * maxA, 1e-6);
  // A table of one's own replaces the built-in presets.
  const std::string table = write("v.json", R"({"parameters":["jaw"],"classes":{
      "rest":{"tensions":{}},"closed":{"tensions":{}},"open":{"tensions":{"jaw":0.9}}},
      "phones":{"B":"closed","M":"closed","AA":"open","UW":"open","IY":"open"}})");
  ASSERT_EQ(sync(wav2s() + " --phonemes " + phones + " --visemes " + table + " -o " + custom).status, 0);
  sm::FrameTracks c = sm::readFrameTracks(custom);
  EXPECT_EQ(c.tracks.size(), 1u);
  EXPECT_NEAR(c.tracks["jaw"][12], 0.9, 1e-6);
}

TEST(SyncCli, AudioOnlyAndFittedPaths) {
  const std::string audioOut = out("a.json");
  ASSERT_EQ(sync(wav2s() + " --recognizer none -o " + audioOut).status, 0);
  sm::FrameTracks a = sm::readFrameTracks(audioOut);
  EXPECT_EQ(a.method, "audio");
  ASSERT_EQ(a.tracks.size(), 1u);
  double inSound = 0, inSilence = 0;
  for (int f = 26; f < 33; ++f) inSound += a.tracks["jaw"][f];  // 1.04-1.32 s, led by a frame
  for (int f = 18; f < 23; ++f) inSilence += a.tracks["jaw"][f];
  EXPECT_GT(inSound, 5 * inSilence + 0.01) << "the jaw opens with the sound";

  const std::string fit = write("fit.json", R"({"keys":[
    {"frame":5,"time_s":0.2,"tensions":{"jaw":0.0}},{"frame":10,"time_s":0.4,"tensions":{"jaw":0.3}},
    {"frame":20,"time_s":0.8,"tensions":{"jaw":0.0}},{"frame":30,"time_s":1.2,"tensions":{"jaw":0.3}},
    {"frame":40,"time_s":1.6,"tensions":{"jaw":0.0}}]})");
  const std::string fitted = out("f.json");
  CliRun r = sync(wav2s() + " --fit " + fit + " -o " + fitted);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("audio-visual offset"), std::string::npos) << r.err;
  sm::FrameTracks f = sm::readFrameTracks(fitted);
  EXPECT_EQ(f.method, "fitted");
  EXPECT_NEAR(f.tracks["jaw"][10], 0.3, 1e-6);
  EXPECT_NEAR(f.tracks["jaw"][15], 0.15, 1e-6);
  const std::string moved = out("m.json");
  ASSERT_EQ(sync(wav2s() + " --fit " + fit + " --av-offset -2 -o " + moved).status, 0);
  EXPECT_NEAR(sm::readFrameTracks(moved).tracks["jaw"][8], 0.3, 1e-6);
  // Keys traced at 25 fps give tracks at 30: each key at its time (0.4 s: frame 12).
  const std::string at30 = out("f30.json");
  r = sync(wav2s() + " --fit " + fit + " --fps 30 -o " + at30);
  ASSERT_EQ(r.status, 0) << r.err;
  sm::FrameTracks g = sm::readFrameTracks(at30);
  EXPECT_EQ(g.frame_count, 60);
  EXPECT_NEAR(g.tracks["jaw"][12], 0.3, 1e-6);
  EXPECT_NEAR(g.tracks["jaw"][36], 0.3, 1e-6);
  EXPECT_EQ(g.key_frames, (std::vector<int>{6, 12, 24, 36, 48}));
}

TEST(SyncCli, BadInputFailsClearlyAndWritesNothing) {
  const std::string target = out("bad.json");
  const std::string overlap = write("overlap.tsv", "0.30 0.40 B\n0.35 0.60 AA1\n");
  CliRun r = sync(wav2s() + " --phonemes " + overlap + " -o " + target);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(overlap + ":2: starts at 0.350 s"), std::string::npos) << r.err;
  const std::string negative = write("negative.tsv", "-0.1 0.2 B\n");
  r = sync(wav2s() + " --phonemes " + negative + " -o " + target);
  EXPECT_NE(r.err.find(negative + ":1: negative time"), std::string::npos) << r.err;
  const std::string late = write("late.tsv", "0.3 0.4 B\n2.5 2.7 AA\n");
  r = sync(wav2s() + " --phonemes " + late + " -o " + target);
  EXPECT_NE(r.err.find(late + ": phones run to 2.70 s, past the end of the audio (2.00 s)"), std::string::npos) << r.err;
  const std::string unknown = write("unknown.tsv", "0.3 0.4 QQ\n");
  r = sync(wav2s() + " --phonemes " + unknown + " -o " + target);
  EXPECT_NE(r.err.find(unknown + ": phones not in the viseme table: 'QQ'"), std::string::npos) << r.err;
  const std::string fitLate = write("late_fit.json", R"({"keys":[{"frame":80,"time_s":3.2,"tensions":{"jaw":0.2}}]})");
  r = sync(wav2s() + " --fit " + fitLate + " -o " + target);
  EXPECT_NE(r.err.find("keys[0] at frame 80 is past the audio's last frame (49)"), std::string::npos) << r.err;
  r = sync(wav2s() + " --phonemes " + write("ok.tsv", kPhones) + " --transcript hello -o " + target);
  EXPECT_EQ(r.status, 2) << "two sources is bad usage";
  r = sync("/nonexistent.wav -o " + target);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("/nonexistent.wav: audio not found"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(target)) << "nothing half-written";
  for (const auto& entry : fs::directory_iterator(scratch()))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();

  // An existing output is kept unless --force.
  write("keep.json", "precious");
  r = sync(wav2s() + " -o " + (scratch() / "keep.json").string());
  EXPECT_EQ(r.status, 1);
  std::ifstream kept(scratch() / "keep.json");
  std::string text;
  kept >> text;
  EXPECT_EQ(text, "precious");
}

TEST(SyncCli, TranscriptOnAGridClip) {
  const fs::path clip = fs::path(PHONOSCOPE_SHARED_DIR) / "corpora/grid/bbaf2n.mpg";
  if (!fs::exists(clip)) GTEST_SKIP() << "GRID clips absent";
  if (!fs::is_directory(recognition::AlignOptions{}.model_dir)) GTEST_SKIP() << "pocketsphinx-en-us not installed";
  const fs::path wav = scratch() / "bbaf2n.wav";
  ASSERT_EQ(std::system(("ffmpeg -nostdin -loglevel error -y -i '" + clip.string() +
                         "' -vn -ac 1 -ar 16000 -c:a pcm_s16le '" + wav.string() + "'").c_str()), 0);
  const std::string tracksPath = out("grid.json"), sheetPath = out("grid.tsv");
  const std::string text = write("bbaf2n.txt", "Bin blue at F two now.\n");
  CliRun r = sync(wav.string() + " --transcript " + text + " -o " + tracksPath + " --sheet " + sheetPath);
  ASSERT_EQ(r.status, 0) << r.err;
  sm::FrameTracks t = sm::readFrameTracks(tracksPath);
  EXPECT_EQ(t.frame_count, 75);
  // Each /b/ of "bin" and "blue" closes the mouth on two frames in a row (led by up to a frame).
  std::ifstream sheet(sheetPath);
  int bilabials = 0;
  for (std::string line; std::getline(sheet, line);) {
    std::istringstream row(line);
    std::string frame;
    std::getline(row, frame, '\t');
    if (line.find("\tB\t") == std::string::npos && line.find("\tB ") == std::string::npos) continue;
    const int f = std::stoi(frame);
    ++bilabials;
    const auto& jaw = t.tracks["jaw"];
    EXPECT_TRUE((jaw[f - 1] == 0.0 && jaw[f] == 0.0) || (jaw[f] == 0.0 && jaw[f + 1] == 0.0))
        << "closed on two frames around the /b/ sounding at frame " << f;
  }
  EXPECT_EQ(bilabials, 2);
}
