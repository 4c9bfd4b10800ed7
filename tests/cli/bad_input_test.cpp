// The bad-input matrix: every subcommand over a table of bad inputs: missing, unreadable
// and folder inputs, inputs that are not what they should be or are past a limit, outputs
// into missing folders, onto folders and onto existing files, extreme option values. Each
// must fail with the right exit status (1 failed, 2 bad usage) and exactly one line on
// standard error naming the file or option and the problem, and leave the folder it ran
// in exactly as it was: nothing created, nothing lost.
#include "program.h"

#include <gtest/gtest.h>

#include <grp.h>
#include <unistd.h>

#include <cstdio>
#include <set>

namespace fs = std::filesystem;
using phonoscope::test::Ran;

namespace {

// The subcommands with a TEST_F below; the program's --help must list no other.
const std::set<std::string> kInTheMatrix = {"analyse", "batch", "compare", "demo", "export", "fit",
                                            "learn", "pose", "render", "rig", "run", "sync", "trace"};

struct Case {
  std::vector<std::string> args;  // after "phonoscope"
  int status;                     // 1 or 2
  std::string says;               // in the one line on standard error
};

// The inputs every case runs among, made once: good ones (by the program itself), bad
// ones, and outputs already there.
class BadInput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = phonoscope::test::scratch("bad_input");
    const auto write = [](const std::string& name, const std::string& bytes) {
      phonoscope::test::writeFile(folder_ / name, bytes);
    };
    std::string frames;
    for (int i = 0; i < 10; ++i) frames += std::string(i ? "," : "") + "{\"jaw\":" + std::to_string(i / 9.0) + "}";
    write("tracks.json", "{\"fps\":25,\"frames\":[" + frames + "]}");
    write("long.json", R"({"fps":1,"frame_count":1000000,"tracks":{}})");
    write("big.json", R"({"fps":25,"frame_count":200000000,"tracks":{}})");
    write("empty.json", "");
    write("garbage.bin", "\x89PNG\r\n\x1a\n not what it says");
    for (const char* ext : {".mp4", ".json", ".png", ".obj", ".tsv"}) {
      write(std::string("existing") + ext, "the user's");
      fs::create_directories(folder_ / (std::string("folder") + ext));
    }
    write("phones.tsv", "0.00 0.10 B bin\n0.10 0.25 IH1 bin\n0.25 0.40 N bin\n");
    write("bad.TextGrid", "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n0\n1\n<exists>\n1\n"
                          "\"IntervalTier\"\n\"phones\"\n0\n1\n-1\n");
    write("phones.TextGrid", "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n0\n0.4\n<exists>\n1\n"
                             "\"IntervalTier\"\n\"phones\"\n0\n0.4\n2\n0\n0.2\n\"M\"\n0.2\n0.4\n\"AA\"\n");
    write("long-word.txt", std::string(300000, 'a'));
    write("latin1.txt", "caf\xE9");
    write("manifest.csv", "audio,transcript\nspeech.wav,bin blue\n");
    write("outside.csv", "audio,transcript\n" + std::string(PHONOSCOPE_CLI) + ",bin blue\n");
    write("header.csv", "audio,colour\nspeech.wav,red\n");
    write("learn-bad-column.csv", "name,colour\nx,red\n");
    write("learn-no-clips.csv", "name,video,transcript\n");
    write("learn-no-phones.csv", "name,keys\nx,keys.json\n");
    write("learn-missing.csv", "name,keys,transcript\nx,missing.json,bin blue\n");
    write("far.json", R"({"format":"phonoscope-keys","version":1,"fps":25,"units":"mm","keys":[)"
                      R"({"frame":0,"points":{"inner_2":[0,1e308],"inner_6":[0,-2]}}]})");
    for (const char* name : {"folder", "full"}) fs::create_directories(folder_ / name);
    write("full/mine.txt", "the user's");
    made({"pose", "--set", "jaw=0.3", "--keys-out", "keys.json"});
    made({"pose", "--rig-out", "rig.json"});
    made({"fit", "keys.json", "-o", "fit.json"});
    made({"render", "tracks.json", "--size", "64x48", "-o", "clip.mp4"});
    ASSERT_EQ(std::system(("espeak-ng -w '" + (folder_ / "speech.wav").string() + "' 'bin blue'").c_str()), 0);
    lock({{"tracks.json", "locked.json"}, {"speech.wav", "locked.wav"}, {"clip.mp4", "locked.mp4"},
          {"phones.tsv", "locked.tsv"}, {"latin1.txt", "locked.txt"}, {"manifest.csv", "locked.csv"}});
    write("locked-row.csv", "audio,transcript\nlocked.wav,bin blue\n");
    // The unreadable cases run as another user, who may leave files here if the program lets it.
    fs::permissions(folder_, fs::perms::all);
  }

  // Copies of good inputs (from -> to) no one but root can read.
  static void lock(const std::vector<std::pair<std::string, std::string>>& copies) {
    for (const auto& [from, to] : copies) {
      fs::copy_file(folder_ / from, folder_ / to);
      fs::permissions(folder_ / to, fs::perms::none);
    }
  }
  static void TearDownTestSuite() { fs::remove_all(folder_); }

  static void made(const std::vector<std::string>& args) {
    const Ran ran = phonoscope::test::runProgram({args, folder_, {}, {}});
    ASSERT_EQ(ran.status, 0) << ran.err;
  }

  // Runs every case in the inputs' folder (`before_exec` in the child first) and checks
  // what it must do.
  static void expectRefused(const std::vector<Case>& cases, const std::function<void()>& before_exec = {}) {
    for (const Case& c : cases) {
      std::string line;
      for (const std::string& a : c.args) line += " " + a.substr(0, 40);
      SCOPED_TRACE("phonoscope" + line);
      EXPECT_TRUE(kInTheMatrix.count(c.args[0])) << "a case of a subcommand the matrix does not list";
      const auto before = phonoscope::test::snapshot(folder_);
      const Ran ran = phonoscope::test::runProgram({c.args, folder_, {}, before_exec});
      EXPECT_EQ(ran.status, c.status) << ran.err;
      const std::vector<std::string> lines = ran.errLines();
      EXPECT_EQ(lines.size(), 1u) << ran.err;
      if (lines.empty()) continue;
      EXPECT_NE(lines[0].find(c.says), std::string::npos) << lines[0];
      EXPECT_LT(lines[0].size(), 400u) << "one clear line, not a dump";
      EXPECT_TRUE(phonoscope::test::snapshot(folder_) == before) << "the folder changed";
    }
  }

  static fs::path folder_;
};

fs::path BadInput::folder_;

// The output cases every command shares: `args` makes the output `option` NAME, which goes
// into a missing folder, onto a folder and onto an existing file of the user's.
std::vector<Case> outputCases(const std::vector<std::string>& args, const std::string& option, const std::string& ext) {
  const auto to = [&](const std::string& name) {
    std::vector<std::string> all = args;
    all.insert(all.end(), {option, name});
    return all;
  };
  std::vector<std::string> forced = to("folder" + ext);
  forced.push_back("--force");
  return {{to("nowhere/new" + ext), 1, "folder nowhere does not exist"},
          {to("folder" + ext), 1, "folder" + ext + ": is a folder, not a file"},
          {forced, 1, "folder" + ext + ": is a folder, not a file"},
          {to("existing" + ext), 1, "existing" + ext + ": output exists (use --force"}};
}

// In the child: become a user who cannot read the locked inputs (root reads any file).
void asAnotherUser() {
  constexpr uid_t nobody = 65534;
  if (::geteuid() == 0 && (::setgroups(0, nullptr) != 0 || ::setgid(nobody) != 0 || ::setuid(nobody) != 0))
    ::_exit(125);
}

std::vector<Case> operator+(std::vector<Case> a, const std::vector<Case>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

TEST_F(BadInput, Render) {
  const std::string caption(1001, 'c');
  const auto render = [](const std::vector<std::string>& more) {
    std::vector<std::string> args{"render", "tracks.json", "-o", "new.mp4"};
    args.insert(args.end(), more.begin(), more.end());
    return args;
  };
  expectRefused(outputCases({"render", "tracks.json"}, "-o", ".mp4") + std::vector<Case>{
      {{"render", "missing.json", "-o", "new.mp4"}, 1, "missing.json: tracks file not found"},
      {{"render", "folder", "-o", "new.mp4"}, 1, "folder: tracks file is not a file"},
      {{"render", "empty.json", "-o", "new.mp4"}, 1, "empty.json: not a JSON tracks file"},
      {{"render", "garbage.bin", "-o", "new.mp4"}, 1, "garbage.bin: not a JSON tracks file"},
      {{"render", "big.json", "-o", "new.mp4"}, 1, "big.json: 200000000 frames, more than 1000000"},
      {{"render", "long.json", "--fps", "1000", "-o", "new.mp4"}, 1, "long.json: 1000000.00 s at 1000 fps"},
      {{"render", "long.json", "--speed", "0.5", "-o", "new.mp4"}, 1, "speed 0.5: 2000000 frames, more than"},
      {{"render", "tracks.json", "-o", "new.avi"}, 2, "-o new.avi: give a .mp4, .mov or .mkv"},
      {render({"--size", "4294967360x48"}), 2, "--size: '4294967360x48' is not WIDTHxHEIGHT"},
      {render({"--size", "0x0"}), 2, "--size: '0x0'"},
      {render({"--size", "65x48"}), 2, "--size 65x48: video needs an even"},
      {render({"--fps", "0"}), 2, "--fps must be in (0, 1000]"},
      {render({"--fps", "1e9"}), 2, "--fps must be in (0, 1000]"},
      {render({"--speed", "0"}), 2, "--speed must be in 0.05..20"},
      {render({"--samples", "3"}), 2, "--samples must be 1, 2, 4 or 8"},
      {render({"--lip-samples", "100000"}), 2, "--lip-samples"},
      {render({"--view", "nowhere"}), 2, "unknown view 'nowhere'"},
      {render({"--background", "red"}), 2, "colour 'red'"},
      {render({"--caption", caption}), 2, "--caption: more than 1000 characters, the limit of a caption"},
      {render({"--caption", "caf\xC3"}), 2, "--caption: not UTF-8 text"},
      {render({"--audio", "missing.wav"}), 1, "missing.wav: audio file not found"},
      {render({"--audio", "folder"}), 1, "folder: audio file is not a file"},
      {render({"--audio", "garbage.bin"}), 1, "garbage.bin"},
      {render({"--backend", "vulkan"}), 2, "--backend"},
      {render({"--bogus"}), 2, "--bogus"},
      {render({"--fps", "-1"}), 2, "--fps must be in (0, 1000]"},
      {render({"--speed", "1e999"}), 2, "--speed"},
      {render({"--shading", "flat"}), 2, "--shading"},
      {render({"--lip-samples", "0"}), 2, "--lip-samples"},
      {render({"--identity", "abc"}), 2, "--identity: 'abc' is not a whole number in 0..999999999999999999"},
      {render({"--identity", "-1"}), 2, "--identity: '-1' is not a whole number in 0..999999999999999999"},
      {render({"--identity", "1.5"}), 2, "--identity: '1.5' is not a whole number"},
      {render({"--identity", "1000000000000000000"}), 2, "--identity: '1000000000000000000' is not a whole number"},
      {render({"--variation", "seven"}), 2, "--variation: 'seven' is not a whole number in 0..999999999999999999"},
      {render({"--variation", "99999999999999999999999"}), 2, "--variation: '99999999999999999999999' is not"},
      {{"render", "tracks.json", "-o", "full/"}, 1, "full: output folder exists and is not empty"},
      {{"render", "tracks.json", "-o", "existing.json/"}, 1, "existing.json: exists and is not a folder"},
      {{"render", "tracks.json", "-o", "nowhere/frames/"}, 1, "folder nowhere does not exist"},
  });
}

TEST_F(BadInput, Pose) {
  expectRefused(outputCases({"pose"}, "-o", ".obj") + outputCases({"pose"}, "--keys-out", ".json") +
                outputCases({"pose"}, "--rig-out", ".json") + std::vector<Case>{
      {{"pose", "--rig", "missing.json"}, 1, "missing.json: rig not found"},
      {{"pose", "--rig", "folder"}, 1, "folder: rig is not a file"},
      {{"pose", "--rig", "garbage.bin"}, 1, "garbage.bin: not a JSON rig"},
      {{"pose", "--set", "jaw=2"}, 2, "--set: parameter 'jaw' = 2.000000 is outside 0..1"},
      {{"pose", "--set", "jaw=1e999"}, 2, "--set jaw=1e999: bad number '1e999'"},
      {{"pose", "--set", "nothing=0.5"}, 2, "--set: unknown parameter 'nothing'"},
      {{"pose", "--set", "jaw"}, 2, "--set jaw: expected NAME=VALUE"},
      {{"pose", "--expression", "grumpy"}, 2, "--expression: unknown expression 'grumpy'"},
      {{"pose", "-o", "new.json"}, 2, "-o new.json: expected .obj, .ply or .png"},
      {{"pose", "--size", "99999x1", "-o", "new.png"}, 2, "--size: '99999x1'"},
      {{"pose", "--lip-samples", "0"}, 2, "--lip-samples must be in 2..64"},
      {{"pose", "--pixels-per-mm", "1e308", "--keys-out", "new.json"}, 2, "--pixels-per-mm must be in 0.01..1000"},
      {{"pose", "--rig", "empty.json"}, 1, "empty.json"},
      {{"pose", "--set", "jaw=nan"}, 2, "--set jaw=nan: bad number 'nan'"},
      {{"pose", "--view", "nowhere", "-o", "new.png"}, 2, "--view"},
      {{"pose", "--identity", "x", "-o", "new.obj"}, 2, "--identity: 'x' is not a whole number"},
      {{"pose", "--identity", "-3"}, 2, "--identity: '-3' is not a whole number"},
      {{"pose", "--variation", "2.5", "-o", "new.png"}, 2, "--variation: '2.5' is not a whole number"},
      {{"pose", "--identity", "3", "--rig", "rig.json"}, 2, "--rig excludes --identity"},
  });
}

TEST_F(BadInput, Rig) {
  expectRefused(outputCases({"rig", "--default"}, "-o", ".json") + std::vector<Case>{
      {{"rig", "-o", "new.json"}, 2, "give a HEAD mesh or --default"},
      {{"rig", "missing.obj", "--default", "-o", "new.json"}, 2, "give a HEAD mesh or --default"},
      {{"rig", "-", "-o", "new.json"}, 2, "HEAD must be a file"},
      {{"rig", "--default", "--landmarks", "tracks.json", "-o", "new.json"}, 2, "--landmarks is for a HEAD mesh"},
      {{"rig", "missing.obj", "-o", "new.json"}, 1, "missing.obj: mesh file not found"},
      {{"rig", "folder", "-o", "new.json"}, 1, "folder: mesh file not found"},
      {{"rig", "existing.obj", "-o", "new.json"}, 1, "existing.obj: not a readable OBJ/PLY mesh"},
      {{"rig", "existing.obj", "--landmarks", "missing.json", "-o", "new.json"}, 1, "existing.obj"},
      {{"rig", "--default", "--character", "x"}, 2, "--character"},
  });
}

TEST_F(BadInput, Analyse) {
  expectRefused(outputCases({"analyse", "speech.wav"}, "-o", ".json") +
                outputCases({"analyse", "speech.wav"}, "--sheet", ".json") + std::vector<Case>{
      {{"analyse", "missing.wav"}, 1, "missing.wav: file not found"},
      {{"analyse", "folder"}, 1, "folder: not a regular file"},
      {{"analyse", "empty.json"}, 1, "empty.json: empty file"},
      {{"analyse", "garbage.bin"}, 1, "garbage.bin: not a readable audio file"},
      {{"analyse", "speech.wav", "--fps", "0"}, 2, "--fps must be in (0, 1000]"},
      {{"analyse", "speech.wav", "--raw-rate", "1"}, 2, "--raw-rate must be in 1000..1000000 Hz"},
      {{"analyse", "speech.wav", "--raw-rate", "1e7"}, 2, "--raw-rate must be in 1000..1000000 Hz"},
      {{"analyse", "speech.wav", "--fps", "1e999"}, 2, "--fps"},
      {{"analyse", "speech.wav", "--format", "xml"}, 2, "--format: xml not in {json,tsv}"},
      {{"analyse", "speech.wav", "-o", "new.json", "--sheet", "new.json"}, 2, "--sheet and -o name the same file"},
  });
}

TEST_F(BadInput, Trace) {
  expectRefused(outputCases({"trace", "clip.mp4"}, "-o", ".json") +
                outputCases({"trace", "clip.mp4", "-o", "new.json"}, "--review", ".png") + std::vector<Case>{
      {{"trace", "missing.mp4"}, 1, "missing.mp4: video not found"},
      {{"trace", "folder"}, 1, "folder: video is not a file"},
      {{"trace", "garbage.bin"}, 1, "garbage.bin: the video has no usable frame size"},
      {{"trace", "clip.mp4", "--every", "0"}, 2, "--every 0: give a whole number of frames in 1..1000000"},
      {{"trace", "clip.mp4", "--every", "-5"}, 2, "--every -5"},
      {{"trace", "clip.mp4", "--landmark-model", "missing.dat", "-o", "new.json"}, 1, "missing.dat: landmark model not found"},
      {{"trace", "clip.mp4", "--review-keys", "keys.json"}, 2, "--review-keys needs --review SHEET.png"},
      {{"trace", "clip.mp4", "--review", "existing.png"}, 1, "existing.png: output exists"},
      {{"trace", "clip.mp4", "--review-keys", "missing.json", "--review", "new.png"}, 1, "missing.json: keys file not found"},
      {{"trace", "clip.mp4", "--review-keys", "garbage.bin", "--review", "new.png"}, 1, "garbage.bin: not a keys file"},
      {{"trace", "clip.mp4", "--landmark-model", "folder", "-o", "new.json"}, 1, "folder: landmark model is not a file"},
      {{"trace", "clip.mp4", "--landmark-model", "garbage.bin", "-o", "new.json"}, 1, "garbage.bin"},
      {{"trace", "clip.mp4", "--every", "1e9"}, 2, "--every"},
      {{"trace", "clip.mp4", "--every", "2", "--all-frames"}, 2, "excludes"},
  });
}

TEST_F(BadInput, Fit) {
  expectRefused(outputCases({"fit", "keys.json"}, "-o", ".json") + std::vector<Case>{
      {{"fit", "missing.json"}, 1, "missing.json: keys file not found"},
      {{"fit", "folder"}, 1, "folder: keys file is not a file"},
      {{"fit", "empty.json"}, 1, "empty.json: empty file, not a keys file"},
      {{"fit", "garbage.bin"}, 1, "garbage.bin: not a keys file"},
      {{"fit", "far.json", "-o", "new.json"}, 1, "far.json: key 0 (frame 0): point inner_2 has a coordinate past"},
      {{"fit", "keys.json", "--rig", "missing.json", "-o", "new.json"}, 1, "missing.json: rig not found"},
      {{"fit", "keys.json", "--rig", "garbage.bin", "-o", "new.json"}, 1, "garbage.bin: not a JSON rig"},
      {{"fit", "keys.json", "--smooth", "-1"}, 2, "--smooth must be a weight >= 0"},
      {{"fit", "keys.json", "--opening-weight", "nan"}, 2, "--opening-weight"},
      {{"fit", "keys.json", "--fps", "0"}, 2, "--fps must be in (0, 1000]"},
      {{"fit", "keys.json", "--image-size", "4294967360x48"}, 2, "--image-size: '4294967360x48'"},
      {{"fit", "keys.json", "--neutral", "99", "-o", "new.json"}, 1, "keys.json: no key at frame 99"},
      {{"fit", "keys.json", "--neutral", "-1", "-o", "new.json"}, 1, "keys.json: no key at frame -1"},
      {{"fit", "keys.json", "--image-size", "0x0"}, 2, "--image-size: '0x0'"},
      {{"fit", "keys.json", "--rig", "folder", "-o", "new.json"}, 1, "folder: rig is not a file"},
  });
}

TEST_F(BadInput, Sync) {
  const auto sync = [](const std::vector<std::string>& more) {
    std::vector<std::string> args{"sync", "speech.wav", "-o", "new.json"};
    args.insert(args.end(), more.begin(), more.end());
    return args;
  };
  expectRefused(outputCases({"sync", "speech.wav"}, "-o", ".json") +
                outputCases({"sync", "speech.wav", "-o", "new.json"}, "--sheet", ".tsv") +
                outputCases({"sync", "speech.wav", "-o", "new.json", "--fit", "fit.json"}, "--phases", ".tsv") +
                std::vector<Case>{
      {{"sync", "missing.wav", "-o", "new.json"}, 1, "missing.wav: audio not found"},
      {{"sync", "folder", "-o", "new.json"}, 1, "folder: audio is not a file"},
      {{"sync", "garbage.bin", "-o", "new.json"}, 1, "garbage.bin: not a readable audio file"},
      {sync({"--phonemes", "missing.tsv"}), 1, "missing.tsv: phoneme file not found"},
      {sync({"--phonemes", "folder"}), 1, "folder: phoneme file is not a file"},
      {sync({"--phonemes", "bad.TextGrid"}), 1, "bad.TextGrid:11: expected interval count"},
      {sync({"--fit", "missing.json"}), 1, "missing.json: fit not found"},
      {sync({"--fit", "keys.json"}), 1, "keys.json: keys[0]: 'tensions' must be an object"},
      {sync({"--keys", "missing.json"}), 1, "missing.json: keys not found"},
      {sync({"--keys", "far.json"}), 1, "far.json: key 0 (frame 0): point inner_2 has a coordinate past"},
      {sync({"--transcript", "long-word.txt"}), 1, "long-word.txt: word 'aaaaaaaaaaaaaaaaaaaa...' has more than 100"},
      {sync({"--transcript", "latin1.txt"}), 1, "latin1.txt: not UTF-8 text"},
      {sync({"--transcript", "..."}), 1, "--transcript: no words to align"},
      {sync({"--transcript", "hi", "--phonemes", "phones.tsv"}), 2, "excludes"},
      {sync({"--keys", "keys.json", "--fit", "fit.json"}), 2, "excludes"},
      {sync({"--recognizer", "vowels"}), 2, "--recognizer"},
      {sync({"--fps", "0"}), 2, "--fps must be in (0, 1000]"},
      {sync({"--lead", "100"}), 2, "--lead must be within -10..10 frames"},
      {sync({"--min-closed", "0"}), 2, "--min-closed must be 1..25 frames"},
      {sync({"--articulation", "5"}), 2, "--articulation must be in 0..2"},
      {sync({"--fit", "fit.json", "--av-offset", "2147483647"}), 2, "--av-offset: '2147483647' is not a whole number"},
      {sync({"--fit", "fit.json", "--av-offset", "500"}), 1, "fit.json: keys moved by 500 frames all fall outside"},
      {sync({"--fit", "fit.json", "--av-offset", "-500"}), 1, "fit.json: keys moved by -500 frames all fall outside"},
      {sync({"--visemes", "missing.json"}), 1, "missing.json: viseme table not found"},
      {sync({"--visemes", "garbage.bin"}), 1, "garbage.bin: not a JSON viseme table"},
      {sync({"--sheet", "new.json"}), 2, "two outputs name new.json"},
      {sync({"--raw-rate", "5"}), 2, "--raw-rate must be in 1000..1000000 Hz"},
      {sync({"--fps", "1e9"}), 2, "--fps must be in (0, 1000]"},
      {sync({"--keys", "folder"}), 1, "folder: keys is not a file"},
      {sync({"--phonemes", "garbage.bin"}), 1, "garbage.bin"},
      {sync({"--phonemes", "phones.TextGrid", "--tier", "nothing"}), 1, "phones.TextGrid: no interval tier named 'nothing'"},
      {sync({"--fit", "fit.json", "--av-offset", "sideways"}), 2, "--av-offset: 'sideways'"},
  });
}

TEST_F(BadInput, Compare) {
  const auto compare = [](const std::vector<std::string>& more) {
    std::vector<std::string> args{"compare", "--reference", "keys.json", "tracks.json"};
    args.insert(args.end(), more.begin(), more.end());
    return args;
  };
  expectRefused(outputCases(compare({}), "-o", ".json") + outputCases(compare({}), "--plot", ".png") +
                outputCases(compare({"--source", "clip.mp4"}), "--video", ".mp4") +
                std::vector<Case>{
      {{"compare", "--reference", "missing.json", "tracks.json"}, 1, "missing.json: keys file not found"},
      {{"compare", "--reference", "folder", "tracks.json"}, 1, "folder: keys file is not a file"},
      {{"compare", "--reference", "keys.json", "missing.json"}, 1, "missing.json: tracks file not found"},
      {{"compare", "--reference", "keys.json", "big.json"}, 1, "big.json: 200000000 frames, more than 1000000"},
      {compare({"--names", "a,b"}), 2, "--names: 2 names for 1 tracks files"},
      {compare({"--names", "caf\xC3"}), 2, "--names: not UTF-8 text"},
      {compare({"--transcript", "hi"}), 2, "--transcript needs --audio"},
      {compare({"--video", "new.mp4"}), 2, "--video and --source go together"},
      {compare({"--view", "split"}), 2, "--view: split does not fit a side-by-side panel"},
      {compare({"--audio", "missing.wav"}), 1, "missing.wav: audio not found"},
      {compare({"--phonemes", "missing.tsv"}), 1, "missing.tsv: phoneme file not found"},
      {compare({"--audio", "speech.wav", "--transcript", "long-word.txt"}), 1, "long-word.txt: word 'aaaa"},
      {compare({"--source", "missing.mp4", "--video", "new.mp4"}), 1, "missing.mp4: video not found"},
      {compare({"--source", "folder", "--video", "new.mp4"}), 1, "folder: video is not a file"},
      {{"compare", "--reference", "garbage.bin", "tracks.json"}, 1, "garbage.bin: not a keys file"},
      {{"compare", "--reference", "keys.json", "folder"}, 1, "folder: tracks file is not a file"},
  });
}

TEST_F(BadInput, Run) {
  const auto run = [](const std::vector<std::string>& more) {
    std::vector<std::string> args{"run", "speech.wav", "--transcript", "bin blue", "-o", "new.mp4"};
    args.insert(args.end(), more.begin(), more.end());
    return args;
  };
  expectRefused(outputCases({"run", "speech.wav", "--transcript", "bin blue"}, "-o", ".mp4") +
                outputCases(run({}), "--tracks-out", ".json") + std::vector<Case>{
      {{"run", "missing.wav", "--transcript", "hi", "-o", "new.mp4"}, 1, "missing.wav: audio not found"},
      {{"run", "folder", "--transcript", "hi", "-o", "new.mp4"}, 1, "folder: audio is not a file"},
      {{"run", "speech.wav", "-o", "new.mp4"}, 2, "give --video or --transcript"},
      {{"run", "speech.wav", "--video", "missing.mp4", "-o", "new.mp4"}, 1, "missing.mp4: video not found"},
      {{"run", "speech.wav", "--transcript", "long-word.txt", "-o", "new.mp4"}, 1, "long-word.txt: word 'aaaa"},
      {{"run", "speech.wav", "--transcript", "hi", "-o", "new.avi"}, 2, "-o new.avi: give a .mp4, .mov or .mkv"},
      {run({"--fps", "0"}), 2, "--fps must be in (0, 1000]"},
      {run({"--size", "4294967360x48"}), 2, "--size: '4294967360x48'"},
      {run({"--caption", std::string(1001, 'c')}), 2, "--caption: more than 1000 characters"},
      {run({"--speed", "100"}), 2, "--speed must be in 0.05..20"},
      {run({"--samples", "3"}), 2, "--samples must be 1, 2, 4 or 8"},
      {run({"--lip-samples", "0"}), 2, "--lip-samples"},
      {run({"--view", "nowhere"}), 2, "--view: unknown view 'nowhere'"},
      {run({"--identity", "0x10"}), 2, "--identity: '0x10' is not a whole number"},
      {run({"--variation", "-5"}), 2, "--variation: '-5' is not a whole number"},
      {run({"--shading", "flat"}), 2, "--shading"},
      {run({"--background", "red"}), 2, "colour 'red'"},
      {{"run", "speech.wav", "--video", "folder", "-o", "new.mp4"}, 1, "folder: video is not a file"},
      {{"run", "speech.wav", "--transcript", "bin blue", "-o", "full/"}, 1, "full: output folder exists and is not empty"},
      {{"run", "speech.wav", "--transcript", "bin blue", "-o", "nowhere/frames/"}, 1, "folder nowhere does not exist"},
  });
}

TEST_F(BadInput, Export) {
  const auto to = [](const std::string& tracks, const std::vector<std::string>& more) {
    std::vector<std::string> args{"export", tracks, "--format", "json", "-o", "new.json"};
    args.insert(args.end(), more.begin(), more.end());
    return args;
  };
  expectRefused(outputCases({"export", "tracks.json", "--format", "json"}, "-o", ".json") + std::vector<Case>{
      {to("missing.json", {}), 1, "missing.json: tracks file not found"},
      {to("folder", {}), 1, "folder: tracks file is not a file"},
      {to("garbage.bin", {}), 1, "garbage.bin: not a JSON tracks file"},
      {to("big.json", {}), 1, "big.json: 200000000 frames, more than 1000000"},
      {to("long.json", {"--fps", "1000"}), 1, "long.json: 1000000.00 s at 1000 fps: 1000000000 frames, more than"},
      {to("tracks.json", {"--fps", "0"}), 2, "--fps must be in (0, 1000]"},
      {to("tracks.json", {"--in-betweens", "2"}), 2, "--in-betweens applies to --format gltf only"},
      {to("tracks.json", {"--sound-file", "caf\xC3"}), 2, "--sound-file: not UTF-8 text"},
      {{"export", "tracks.json", "--format", "nope", "-o", "new.json"}, 2, "--format: nope not in"},
      {{"export", "tracks.json", "--format", "gltf", "--in-betweens", "9", "-o", "new.glb"}, 2, "--in-betweens must be 1..8"},
      {to("tracks.json", {"--fps", "1e9"}), 2, "--fps must be in (0, 1000]"},
      {{"export", "long.json", "--format", "moho", "--fps", "1000", "-o", "new.dat"}, 1, "long.json: 1000000.00 s at 1000 fps"},
      {{"export", "empty.json", "--format", "json", "-o", "new.json"}, 1, "empty.json: not a JSON tracks file"},
  });
}

TEST_F(BadInput, Batch) {
  const auto batch = [](const std::vector<std::string>& more) {
    std::vector<std::string> args{"batch", "manifest.csv", "-o", "out/"};
    args.insert(args.end(), more.begin(), more.end());
    return args;
  };
  expectRefused({
      {{"batch", "missing.csv", "-o", "out/"}, 1, "missing.csv: manifest not found"},
      {{"batch", "folder", "-o", "out/"}, 1, "folder: manifest is not a file"},
      {{"batch", "header.csv", "-o", "out/"}, 1, "header.csv: unknown column 'colour'"},
      {{"batch", "garbage.bin", "-o", "out/"}, 1, "garbage.bin: the header: not UTF-8 text"},
      {{"batch", "outside.csv", "--row", "1", "-o", "out/"}, 1, "row 1 (line 2): " PHONOSCOPE_CLI ": audio outside"},
      {{"batch", "manifest.csv", "-o", "existing.json"}, 1, "existing.json: cannot make the output folder"},
      {batch({"--row", "0"}), 2, "--row must be a row number"},
      {batch({"--row", "5"}), 1, "--row 5: manifest.csv has 1 rows"},
      {batch({"--jobs", "0"}), 2, "--jobs must be in 1..1024"},
      {batch({"--jobs", "5000"}), 2, "--jobs must be in 1..1024"},
      {batch({"--shard", "3/2"}), 2, "--shard 3/2: give I/N with 0 <= I < N"},
      {batch({"--row", "1", "--shard", "0/2"}), 2, "give --row or --shard, not both"},
      {batch({"--fps", "0"}), 2, "--fps must be in (0, 1000]"},
      {batch({"--size", "4294967360x48"}), 2, "--size: '4294967360x48'"},
      {batch({"--view", "nowhere"}), 2, "--view: unknown view 'nowhere'"},
      {batch({"--allow-inputs-under", "missing"}), 1, "missing: the folder --allow-inputs-under names does not exist"},
      {batch({"--allow-inputs-under", "existing.json"}), 1, "existing.json"},
      {batch({"--jobs", "-1"}), 2, "--jobs must be in 1..1024"},
      {batch({"--shading", "flat"}), 2, "--shading: unknown shading 'flat'"},
      {batch({"--background", "red"}), 2, "--background: colour 'red'"},
  });
}

TEST_F(BadInput, Learn) {
  expectRefused({
      {{"learn", "missing.csv", "-o", "new.json"}, 1, "missing.csv: manifest not found"},
      {{"learn", "folder", "-o", "new.json"}, 1, "folder: manifest is not a file"},
      {{"learn", "learn-bad-column.csv", "-o", "new.json"}, 1, "learn-bad-column.csv: unknown column 'colour'"},
      {{"learn", "learn-no-clips.csv", "-o", "new.json"}, 1, "learn-no-clips.csv: no clips"},
      {{"learn", "learn-no-phones.csv", "-o", "new.json"}, 1, "give a transcript or phone timings"},
      {{"learn", "learn-missing.csv", "-o", "new.json"}, 1, "missing.json"},
      {{"learn", "learn-no-phones.csv", "-o", "nowhere/new.json"}, 1, "nowhere"},
      {{"learn", "learn-no-phones.csv", "-o", "folder"}, 1, "folder"},
      {{"learn", "learn-no-phones.csv", "-o", "full/mine.txt"}, 1, "exists"},
      {{"learn", "learn-no-phones.csv"}, 2, "-o"},
  });
}

TEST_F(BadInput, Demo) {
  expectRefused({
      {{"demo", "-o", "full/"}, 1, "full: output folder exists and is not empty"},
      {{"demo", "-o", "nowhere/new/"}, 1, "nowhere/new: folder nowhere does not exist"},
      {{"demo", "-o", "existing.json"}, 1, "existing.json: exists and is not a folder"},
  });
}

// Inputs that are there but cannot be read, one line each, naming the file.
TEST_F(BadInput, Unreadable) {
  // The cases run as another user, who must be able to reach the program: a clone in a
  // private folder (mktemp -d makes them 0700) keeps it out.
  if (phonoscope::test::runProgram({{"--version"}, folder_, {}, asAnotherUser}).status != 0)
    GTEST_SKIP() << "another user cannot run " << PHONOSCOPE_CLI << " (a private folder on its path), so the "
                 << "unreadable-input cases cannot run here";
  expectRefused({
      {{"render", "locked.json", "-o", "new.mp4"}, 1, "locked.json: tracks file cannot be read"},
      {{"render", "tracks.json", "--audio", "locked.wav", "-o", "new.mp4"}, 1, "locked.wav: audio file cannot be read"},
      {{"pose", "--rig", "locked.json"}, 1, "locked.json: rig cannot be read"},
      {{"analyse", "locked.wav"}, 1, "locked.wav: cannot be read"},
      {{"trace", "locked.mp4"}, 1, "locked.mp4: video cannot be read"},
      {{"trace", "clip.mp4", "--landmark-model", "locked.json"}, 1, "locked.json: landmark model cannot be read"},
      {{"trace", "clip.mp4", "--review-keys", "locked.json", "--review", "new.png"}, 1, "locked.json: keys file cannot be read"},
      {{"fit", "locked.json", "-o", "new.json"}, 1, "locked.json: keys file cannot be read"},
      {{"fit", "keys.json", "--rig", "locked.json", "-o", "new.json"}, 1, "locked.json: rig cannot be read"},
      {{"sync", "locked.wav", "-o", "new.json"}, 1, "locked.wav: audio cannot be read"},
      {{"sync", "speech.wav", "--phonemes", "locked.tsv", "-o", "new.json"}, 1, "locked.tsv: phoneme file cannot be read"},
      {{"sync", "speech.wav", "--fit", "locked.json", "-o", "new.json"}, 1, "locked.json: fit cannot be read"},
      {{"sync", "speech.wav", "--keys", "locked.json", "-o", "new.json"}, 1, "locked.json: keys cannot be read"},
      {{"sync", "speech.wav", "--transcript", "locked.txt", "-o", "new.json"}, 1, "locked.txt: cannot read"},
      {{"sync", "speech.wav", "--visemes", "locked.json", "-o", "new.json"}, 1, "locked.json: viseme table cannot be read"},
      {{"compare", "--reference", "locked.json", "tracks.json"}, 1, "locked.json: keys file cannot be read"},
      {{"compare", "--reference", "keys.json", "locked.json"}, 1, "locked.json: tracks file cannot be read"},
      {{"compare", "--reference", "keys.json", "tracks.json", "--audio", "locked.wav"}, 1, "locked.wav: audio cannot be read"},
      {{"compare", "--reference", "keys.json", "tracks.json", "--phonemes", "locked.tsv"}, 1, "locked.tsv: phoneme file cannot be read"},
      {{"compare", "--reference", "keys.json", "tracks.json", "--source", "locked.mp4", "--video", "new.mp4"}, 1, "locked.mp4: video cannot be read"},
      {{"run", "locked.wav", "--transcript", "bin blue", "-o", "new.mp4"}, 1, "locked.wav: audio cannot be read"},
      {{"run", "speech.wav", "--video", "locked.mp4", "-o", "new.mp4"}, 1, "locked.mp4: video cannot be read"},
      {{"run", "speech.wav", "--transcript", "locked.txt", "-o", "new.mp4"}, 1, "locked.txt: cannot read"},
      {{"export", "locked.json", "--format", "json", "-o", "new.json"}, 1, "locked.json: tracks file cannot be read"},
      {{"batch", "locked.csv", "-o", "out/"}, 1, "locked.csv: manifest cannot be read"},
      {{"batch", "locked-row.csv", "--row", "1", "-o", "out/"}, 1, "locked.wav"},
  }, asAnotherUser);
}

// The matrix covers every subcommand the program lists in its --help.
TEST(BadInputMatrix, CoversEverySubcommand) {
  FILE* help = ::popen((std::string(PHONOSCOPE_CLI) + " --help").c_str(), "r");
  ASSERT_NE(help, nullptr);
  std::set<std::string> listed;
  bool inList = false;
  for (char buffer[512]; std::fgets(buffer, sizeof buffer, help);) {
    const std::string line = buffer;
    if (line.rfind("Subcommands:", 0) == 0)
      inList = true;
    else if (inList && line.size() > 2 && line[0] == ' ' && line[2] != ' ')
      listed.insert(line.substr(2, line.find_first_of(" ,", 2) - 2));  // "analyse, analyze": the name
  }
  ASSERT_EQ(::pclose(help), 0);
  EXPECT_EQ(listed, kInTheMatrix);
}
