// The batch command end to end on eight short sentences spoken by espeak-ng at test time
// (transcripts the same text): the clips and metadata against sync + render run by hand,
// two jobs against one (same bytes), a batch killed halfway and resumed (finished rows not
// redone, half-finished ones redone), shards run side by side against the unsharded run,
// and bad rows reported by number and skipped.
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <tuple>
#include <unistd.h>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::vector<std::string>& sentences() {
  // Spoken by espeak-ng at 190 words a minute, each aligns with PocketSphinx.
  static const std::vector<std::string> s{"bin blue at f two now",    "lay red by g nine soon",
                                          "place green in d five please", "bin red at s three now",
                                          "lay green by k seven soon", "set red with l zero again",
                                          "lay white at b four now",   "set blue by a one soon"};
  return s;
}

std::string shellQuoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct CliRun {
  int status = -1;
  std::string err;  // standard error
};

CliRun shell(const std::string& command, const fs::path& errFile) {
  const int raw = std::system((command + " 2> " + shellQuoted(errFile.string()) + " < /dev/null").c_str());
  std::ifstream in(errFile);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, text.str()};
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A scratch folder of this test process with the spoken sentences and a manifest of them.
class BatchCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::temp_directory_path() / ("phonoscope_batch_" + std::string(info->name()) + "_" +
                                         std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "speech");
    std::string csv = "audio,transcript\n";
    for (std::size_t i = 0; i < sentences().size(); ++i) {
      const std::string wav = "speech/s" + std::to_string(i + 1) + ".wav";
      CliRun r = shell("espeak-ng -s 190 -w " + shellQuoted((root_ / wav).string()) + " " + shellQuoted(sentences()[i]),
                    root_ / "espeak.err");
      ASSERT_EQ(r.status, 0) << "espeak-ng: " << r.err;
      csv += wav + "," + sentences()[i] + "\n";
    }
    manifest_ = write("manifest.csv", csv);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(root_);
  }

  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(root_ / name, std::ios::binary) << text;
    return (root_ / name).string();
  }

  // phonoscope --quiet ARGS, small clips unless the arguments say otherwise.
  CliRun cli(const std::string& args) {
    return shell(shellQuoted(PHONOSCOPE_CLI) + " --quiet " + args, root_ / "cli.err");
  }
  CliRun batch(const std::string& out, const std::string& more = "", const std::string& manifest = "") {
    return cli("batch " + shellQuoted(manifest.empty() ? manifest_ : manifest) + " --size 160x120 -o " +
               shellQuoted((root_ / out).string()) + " " + more);
  }

  fs::path root_;
  std::string manifest_;
};

std::string rowId(int row) {
  char text[8];
  std::snprintf(text, sizeof text, "%04d", row);
  return text;
}

// Names of the files in `folder`.
std::set<std::string> files(const fs::path& folder) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(folder)) names.insert(e.path().filename().string());
  return names;
}

std::set<std::string> outputsOfRows(const std::vector<int>& rows) {
  std::set<std::string> names;
  for (int r : rows) names.insert({rowId(r) + ".mp4", rowId(r) + ".json"});
  return names;
}

std::vector<int> rowsUpTo(int n) {
  std::vector<int> rows;
  for (int r = 1; r <= n; ++r) rows.push_back(r);
  return rows;
}

// Every file of `a` equals the file of the same name in `b`, and both hold the same names.
void expectSameFiles(const fs::path& a, const fs::path& b) {
  ASSERT_EQ(files(a), files(b));
  for (const std::string& name : files(a)) EXPECT_TRUE(readFile(a / name) == readFile(b / name)) << name << " differs";
}

struct VideoStream {
  int width = 0, height = 0, frames = 0;
  bool audio = false;
};

VideoStream probe(const fs::path& clip) {
  VideoStream v;
  const std::string command = "ffprobe -v error -count_frames -show_entries stream=codec_type,width,height,"
                              "nb_read_frames -of json " + shellQuoted(clip.string());
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return v;
  std::string text;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) text.append(buffer, n);
  pclose(pipe);
  json info = json::parse(text, nullptr, false);
  if (!info.is_object()) return v;
  for (const json& s : info["streams"]) {
    if (s.value("codec_type", "") == "audio") v.audio = true;
    if (s.value("codec_type", "") != "video") continue;
    v.width = s.value("width", 0), v.height = s.value("height", 0);
    v.frames = std::stoi(s.value("nb_read_frames", "0"));
  }
  return v;
}

// Whether a time is written to the microsecond.
bool toTheMicrosecond(double t) { return std::abs(t * 1e6 - std::round(t * 1e6)) < 1e-3; }

// The labels of a row: times to the microsecond with the frames they hold; per clip frame
// 20 mouth points inside the image and their box, the inner opening (points 14 and 18: the
// 68-point model's 62 and 66) following the jaw of the tracks.
void expectGoodLabels(const json& meta, const VideoStream& v) {
  EXPECT_EQ(meta["program"].get<std::string>().rfind("phonoscope ", 0), 0u);
  for (const char* kind : {"words", "phones"})
    for (const json& w : meta[kind]) {
      const double start = w["start_s"], end = w["end_s"];
      EXPECT_TRUE(toTheMicrosecond(start) && toTheMicrosecond(end)) << w.dump();
      EXPECT_EQ(w["frames"][0], int(std::floor(start * 25 + 1e-6))) << w.dump();
      EXPECT_EQ(w["frames"][1], std::max(int(w["frames"][0]), int(std::ceil(end * 25 - 1e-6)) - 1)) << w.dump();
    }
  ASSERT_EQ(meta["frames"].size(), std::size_t(v.frames));
  std::vector<double> opening, jaw = meta["tracks"]["tracks"]["jaw"];
  for (const json& f : meta["frames"]) {
    ASSERT_EQ(f["mouth"].size(), 20u);
    const double x0 = f["box"][0], y0 = f["box"][1], x1 = f["box"][2], y1 = f["box"][3];
    EXPECT_TRUE(0 < x0 && x0 < x1 && x1 < v.width && 0 < y0 && y0 < y1 && y1 < v.height) << f["box"].dump();
    for (const json& p : f["mouth"]) {
      EXPECT_GE(double(p[0]), x0 - 0.01);
      EXPECT_LE(double(p[1]), y1 + 0.01);
    }
    opening.push_back(double(f["mouth"][18][1]) - double(f["mouth"][14][1]));
  }
  double ma = 0, mb = 0, sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < jaw.size(); ++i) ma += opening[i] / jaw.size(), mb += jaw[i] / jaw.size();
  for (std::size_t i = 0; i < jaw.size(); ++i)
    sab += (opening[i] - ma) * (jaw[i] - mb), saa += (opening[i] - ma) * (opening[i] - ma), sbb += (jaw[i] - mb) * (jaw[i] - mb);
  EXPECT_GT(sab / std::sqrt(saa * sbb), 0.8) << "the labelled opening follows the jaw";
}

// The metadata of a row, checked against its sentence and its clip.
void expectGoodRow(const fs::path& out, int row) {
  SCOPED_TRACE("row " + std::to_string(row));
  const json meta = json::parse(readFile(out / (rowId(row) + ".json")));
  EXPECT_EQ(meta["id"], rowId(row));
  EXPECT_EQ(meta["row"], row);
  EXPECT_EQ(meta["clip"], rowId(row) + ".mp4");
  EXPECT_EQ(meta["request"]["transcript"], sentences()[row - 1]);
  EXPECT_EQ(meta["request"]["size"], "160x120");
  EXPECT_EQ(meta["request"]["view"], "front");
  EXPECT_EQ(meta["request"]["fps"], 25.0);
  const double duration_s = meta["duration_s"];
  EXPECT_GT(duration_s, 0.8);
  // Words of the transcript in order; phones in order inside the sound.
  std::vector<std::string> words, said;
  std::istringstream in(sentences()[row - 1]);
  for (std::string w; in >> w;) said.push_back(w);
  for (const json& w : meta["words"]) words.push_back(w["word"]);
  EXPECT_EQ(words, said);
  ASSERT_GE(meta["phones"].size(), said.size());
  double last_s = 0;
  for (const json& p : meta["phones"]) {
    EXPECT_GE(p["start_s"].get<double>(), last_s - 1e-9);
    EXPECT_GT(p["end_s"].get<double>(), p["start_s"].get<double>());
    last_s = p["end_s"];
  }
  EXPECT_LE(last_s, duration_s + 1e-6);
  // Tracks cover the sound at 25 fps; the clip has one frame per track frame, with sound.
  const int frames = meta["tracks"]["frame_count"];
  EXPECT_EQ(frames, int(std::ceil(duration_s * 25 - 1e-6)));
  EXPECT_EQ(meta["tracks"]["tracks"]["jaw"].size(), std::size_t(frames));
  const VideoStream v = probe(out / (rowId(row) + ".mp4"));
  EXPECT_EQ(v.width, 160);
  EXPECT_EQ(v.height, 120);
  EXPECT_EQ(v.frames, frames);
  EXPECT_TRUE(v.audio);
  expectGoodLabels(meta, v);
}

struct FileStamp {
  ino_t inode = 0;
  std::int64_t mtime_ns = 0;
  bool operator==(const FileStamp& o) const { return inode == o.inode && mtime_ns == o.mtime_ns; }
};

FileStamp stamp(const fs::path& path) {
  struct stat s {};
  if (::stat(path.c_str(), &s) != 0) return {};
  return {s.st_ino, std::int64_t(s.st_mtim.tv_sec) * 1000000000 + s.st_mtim.tv_nsec};
}

// Starts `args` in a process group of its own (killed as a terminal's Ctrl-C would kill it).
pid_t startInGroup(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    freopen("/dev/null", "w", stderr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  setpgid(pid, pid);
  return pid;
}

int countOf(const fs::path& folder, const std::string& ext) {
  int n = 0;
  for (const std::string& name : files(folder)) n += fs::path(name).extension() == ext && name[0] != '.';
  return n;
}

}  // namespace

// Two jobs make the same bytes as one; each row's tracks are what phonoscope sync makes and
// its clip what phonoscope render makes from them.
TEST_F(BatchCommand, TwoJobsMakeTheBytesOfOneJobAndOfSyncAndRender) {
  CliRun one = batch("one", "--jobs 1");
  ASSERT_EQ(one.status, 0) << one.err;
  CliRun two = batch("two", "--jobs 2");
  ASSERT_EQ(two.status, 0) << two.err;
  EXPECT_EQ(files(root_ / "one"), outputsOfRows(rowsUpTo(8)));
  expectSameFiles(root_ / "one", root_ / "two");
  for (int row = 1; row <= 8; ++row) expectGoodRow(root_ / "one", row);

  const std::string wav = (root_ / "speech" / "s3.wav").string();
  CliRun sync = cli("sync " + shellQuoted(wav) + " --transcript " + shellQuoted(sentences()[2]) + " --fps 25 -o " +
                 shellQuoted((root_ / "s3.tracks.json").string()));
  ASSERT_EQ(sync.status, 0) << sync.err;
  // sync's tracks also name the sound synced to (the batch's metadata names the row's audio).
  json synced = json::parse(readFile(root_ / "s3.tracks.json"));
  EXPECT_EQ(synced["sound_file"], wav);
  synced.erase("sound_file");
  EXPECT_EQ(synced, json::parse(readFile(root_ / "one" / "0003.json"))["tracks"]);
  CliRun render = cli("render " + shellQuoted((root_ / "s3.tracks.json").string()) + " --audio " + shellQuoted(wav) +
                   " --size 160x120 -o " + shellQuoted((root_ / "s3.mp4").string()));
  ASSERT_EQ(render.status, 0) << render.err;
  EXPECT_TRUE(readFile(root_ / "s3.mp4") == readFile(root_ / "one" / "0003.mp4"));
}

// Killed after some rows are done; one unfinished row is left half-written by hand (a clip
// without metadata, a temporary). The rerun redoes only the unfinished rows.
TEST_F(BatchCommand, KilledHalfwayThenRerunCompletesWithoutRedoingFinishedRows) {
  const fs::path out = root_ / "out";
  fs::create_directories(out);
  const pid_t killed = startInGroup({PHONOSCOPE_CLI, "--quiet", "batch", manifest_, "--size", "160x120", "--jobs",
                                    "1", "-o", out.string()});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(3);
  while (countOf(out, ".json") < 3 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(-killed, SIGKILL);
  waitpid(killed, nullptr, 0);

  std::map<std::string, FileStamp> finished;
  std::vector<int> unfinished;
  for (int row = 1; row <= 8; ++row) {
    const std::string id = rowId(row);
    if (fs::exists(out / (id + ".json"))) {
      ASSERT_TRUE(fs::exists(out / (id + ".mp4"))) << "metadata without its clip: " << id;
      finished[id + ".json"] = stamp(out / (id + ".json"));
      finished[id + ".mp4"] = stamp(out / (id + ".mp4"));
    } else {
      unfinished.push_back(row);
    }
  }
  ASSERT_GE(finished.size(), 6u) << "the batch was killed before three rows were done";
  ASSERT_FALSE(unfinished.empty()) << "the batch finished before it could be killed";
  const std::string half = rowId(unfinished.back());
  write("out/" + half + ".mp4", "the first bytes of a clip");
  write("out/." + half + ".tmp99999.mp4", "a temporary");

  CliRun rerun = batch("out", "--jobs 2");
  ASSERT_EQ(rerun.status, 0) << rerun.err;
  EXPECT_EQ(files(out), outputsOfRows(rowsUpTo(8)));  // no temporaries left
  for (const auto& [name, before] : finished) EXPECT_TRUE(stamp(out / name) == before) << name << " was redone";
  for (int row = 1; row <= 8; ++row) expectGoodRow(out, row);

  const FileStamp redone = stamp(out / (half + ".mp4"));
  CliRun again = cli("batch " + shellQuoted(manifest_) + " --size 160x120 -o " + shellQuoted(out.string()));
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_TRUE(stamp(out / (half + ".mp4")) == redone) << "a finished row was redone";
}

// Three shards of the first five rows run side by side, as a job array would run them: each
// makes its own rows only (rows 1, 4 / 2, 5 / 3), together the bytes of the unsharded run.
TEST_F(BatchCommand, ShardsTogetherMakeTheUnshardedRun) {
  std::string csv = "audio,transcript\n";
  for (int row = 1; row <= 5; ++row) csv += "speech/s" + std::to_string(row) + ".wav," + sentences()[row - 1] + "\n";
  const std::string five = write("five.csv", csv);
  CliRun whole = batch("whole", "--jobs 2", five);
  ASSERT_EQ(whole.status, 0) << whole.err;
  EXPECT_EQ(files(root_ / "whole"), outputsOfRows(rowsUpTo(5)));
  std::vector<pid_t> shards;
  for (int i = 0; i < 3; ++i)
    shards.push_back(startInGroup({PHONOSCOPE_CLI, "--quiet", "batch", five, "--size", "160x120", "--jobs", "1",
                                   "--shard", std::to_string(i) + "/3", "-o",
                                   (root_ / ("shard" + std::to_string(i))).string()}));
  for (pid_t pid : shards) {
    int status = -1;
    waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  EXPECT_EQ(files(root_ / "shard0"), outputsOfRows({1, 4}));
  EXPECT_EQ(files(root_ / "shard1"), outputsOfRows({2, 5}));
  EXPECT_EQ(files(root_ / "shard2"), outputsOfRows({3}));
  for (int i = 0; i < 3; ++i)
    for (const std::string& name : files(root_ / ("shard" + std::to_string(i))))
      EXPECT_TRUE(readFile(root_ / ("shard" + std::to_string(i)) / name) == readFile(root_ / "whole" / name))
          << name << " of shard " << i << " differs";
}

// Bad rows (a missing file, bad options, audio that is not sound) are reported by row and
// line and skipped; the others are made; the exit status says not all rows succeeded.
// A row changed since its clip was made is not overwritten without --force.
TEST_F(BatchCommand, BadRowsAreReportedByNumberAndSkipped) {
  write("speech/noise.wav", "this is not a sound file");
  const std::string manifest = write("bad.csv",
                                     "id,audio,transcript,view,fps,video\n"
                                     "good,speech/s1.wav,bin blue at f two now,,,\n"
                                     "lost,speech/missing.wav,lay red,,,\n"
                                     "odd,speech/s2.wav,lay red by g nine soon,sideways,,\n"
                                     "slow,speech/s2.wav,lay red by g nine soon,,0,\n"
                                     "noise,speech/noise.wav,lay red,,,\n"
                                     "video,speech/s2.wav,,,,speech/s2.wav\n"
                                     "fine,speech/s2.wav,lay red by g nine soon,mouth,,\n");
  const bool haveRun = cli("run --help > /dev/null").status == 0;
  CliRun r = batch("bad", "--jobs 2", manifest);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("bad.csv: row 2 (line 3): speech/missing.wav: audio not found"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bad.csv: row 3 (line 4): unknown view 'sideways'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bad.csv: row 4 (line 5): fps '0'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bad.csv: row 5 (line 6): "), std::string::npos) << r.err;
  if (!haveRun) {
    EXPECT_NE(r.err.find("bad.csv: row 6 (line 7): video rows are not supported"), std::string::npos) << r.err;
  }
  std::set<std::string> made = files(root_ / "bad");
  if (haveRun) {  // the video row is the run command's to judge
    made.erase("video.mp4"), made.erase("video.json");
  } else {
    EXPECT_NE(r.err.find("2 made, 0 already done, 5 failed, of 7 rows"), std::string::npos) << r.err;
  }
  EXPECT_EQ(made, (std::set<std::string>{"good.mp4", "good.json", "fine.mp4", "fine.json"}));

  // The good rows again, one of them changed: refused without --force, redone with it.
  const std::string changed = write("changed.csv",
                                    "id,audio,transcript,view\n"
                                    "good,speech/s1.wav,bin blue at f two now,\n"
                                    "fine,speech/s2.wav,lay red by g nine soon,side\n");
  const FileStamp before = stamp(root_ / "bad" / "fine.mp4");
  CliRun refused = batch("bad", "", changed);
  EXPECT_EQ(refused.status, 1);
  EXPECT_NE(refused.err.find("row 2 (line 3): " + (root_ / "bad" / "fine.json").string() +
                             ": made from other options or not a batch's (use --force to redo)"),
            std::string::npos)
      << refused.err;
  EXPECT_NE(refused.err.find("0 made, 1 already done, 1 failed"), std::string::npos) << refused.err;
  EXPECT_TRUE(stamp(root_ / "bad" / "fine.mp4") == before);
  CliRun forced = batch("bad", "--row 2 --force", changed);
  EXPECT_EQ(forced.status, 0) << forced.err;
  EXPECT_EQ(json::parse(readFile(root_ / "bad" / "fine.json"))["request"]["view"], "side");
}

TEST_F(BatchCommand, MouthCropClipsShowTheLabelledMouthAtAFixedSize) {
  const std::string manifest = write("crop.csv",
                                     "id,audio,transcript,mouth_crop\n"
                                     "own,speech/s1.wav,bin blue at f two now,48x32\n"
                                     "given,speech/s2.wav,lay red by g nine soon,\n"
                                     "huge,speech/s2.wav,lay red by g nine soon,200x100\n"
                                     "odd,speech/s2.wav,lay red by g nine soon,47x32\n");
  CliRun r = batch("crop", "--mouth-crop 32x32 --jobs 1", manifest);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("crop.csv: row 3 (line 4): mouth_crop 200x100 is larger than the frame (160x120)"),
            std::string::npos) << r.err;
  EXPECT_NE(r.err.find("crop.csv: row 4 (line 5): mouth_crop 47x32: video needs an even width and height"),
            std::string::npos) << r.err;
  EXPECT_EQ(files(root_ / "crop"), (std::set<std::string>{"own.mp4", "own.json", "own.mouth.mp4", "given.mp4",
                                                         "given.json", "given.mouth.mp4"}));
  for (const auto& [id, w, h] : {std::tuple{"own", 48, 32}, std::tuple{"given", 32, 32}}) {
    const json meta = json::parse(readFile(root_ / "crop" / (std::string(id) + ".json")));
    const VideoStream mouth = probe(root_ / "crop" / (std::string(id) + ".mouth.mp4"));
    EXPECT_EQ(mouth.width, w) << id;
    EXPECT_EQ(mouth.height, h) << id;
    EXPECT_EQ(mouth.frames, probe(root_ / "crop" / (std::string(id) + ".mp4")).frames) << id;
    EXPECT_EQ(meta["mouth_clip"], std::string(id) + ".mouth.mp4");
    // A window of one size for the clip, of the crop's aspect, in the frame; each frame's
    // holds that frame's mouth box (no head motion here: every frame's is the same).
    const double cw = meta["mouth_crop"]["width"], ch = meta["mouth_crop"]["height"];
    EXPECT_NEAR(ch / cw, double(h) / w, 0.05) << id;
    for (const json& f : meta["frames"]) {
      const double x = f["mouth_crop"][0], y = f["mouth_crop"][1];
      EXPECT_EQ(f["mouth_crop"], meta["frames"][0]["mouth_crop"]) << id;
      EXPECT_GE(x, 0) << id;
      EXPECT_GE(y, 0) << id;
      EXPECT_LE(x + cw, 160) << id;
      EXPECT_LE(y + ch, 120) << id;
      EXPECT_GE(double(f["box"][0]), x) << id;
      EXPECT_GE(double(f["box"][1]), y) << id;
      EXPECT_LE(double(f["box"][2]), x + cw) << id;
      EXPECT_LE(double(f["box"][3]), y + ch) << id;
    }
  }
}

TEST_F(BatchCommand, IdentityAndVariationColumnsMakeOtherFacesAndSayWhichInTheLabels) {
  const std::string manifest = write("faces.csv",
                                     "id,audio,transcript,identity,variation,shading,background\n"
                                     "plain,speech/s1.wav,bin blue at f two now,,,,\n"
                                     "other,speech/s1.wav,bin blue at f two now,7,,,\n"
                                     "moving,speech/s1.wav,bin blue at f two now,7,3,gouraud,#304050\n"
                                     "bad,speech/s1.wav,bin blue at f two now,seven,,,\n"
                                     "neg,speech/s1.wav,bin blue at f two now,,-1,,\n");
  CliRun r = batch("faces", "--jobs 2", manifest);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("faces.csv: row 4 (line 5): identity: 'seven' is not a whole number in 0..999999999999999999"),
            std::string::npos) << r.err;
  EXPECT_NE(r.err.find("faces.csv: row 5 (line 6): variation: '-1' is not a whole number"), std::string::npos)
      << r.err;
  EXPECT_EQ(files(root_ / "faces"), (std::set<std::string>{"plain.mp4", "plain.json", "other.mp4", "other.json",
                                                          "moving.mp4", "moving.json"}));
  const json plain = json::parse(readFile(root_ / "faces" / "plain.json"));
  const json other = json::parse(readFile(root_ / "faces" / "other.json"));
  const json moving = json::parse(readFile(root_ / "faces" / "moving.json"));
  EXPECT_EQ(plain["identity"]["seed"], 0);
  EXPECT_EQ(plain["variation"]["seed"], 0);
  EXPECT_EQ(other["identity"]["seed"], 7);
  EXPECT_EQ(other["request"]["identity"], 7);
  EXPECT_EQ(moving["variation"]["seed"], 3);
  EXPECT_EQ(moving["request"]["shading"], "gouraud");
  for (const char* key : {"face_width", "face_length", "nose_size", "lip_thickness", "skin_tone"})
    EXPECT_TRUE(other["identity"][key].is_number()) << key;
  EXPECT_NE(other["identity"]["face_width"], plain["identity"]["face_width"]);
  EXPECT_TRUE(moving["variation"]["camera"]["azimuth_deg"].is_number());
  // The same words on other faces: the same timings, other clips and other mouth points.
  EXPECT_EQ(other["words"], plain["words"]);
  EXPECT_NE(readFile(root_ / "faces" / "other.mp4"), readFile(root_ / "faces" / "plain.mp4"));
  EXPECT_NE(other["frames"], plain["frames"]);
  EXPECT_NE(moving["frames"], other["frames"]);
  // Rerun: the rows made are done (their requests match), the bad ones fail again.
  const FileStamp before = stamp(root_ / "faces" / "moving.mp4");
  CliRun again = batch("faces", "--jobs 2", manifest);
  EXPECT_EQ(again.status, 1);
  EXPECT_NE(again.err.find("0 made, 3 already done, 2 failed"), std::string::npos) << again.err;
  EXPECT_TRUE(stamp(root_ / "faces" / "moving.mp4") == before);
}

TEST_F(BatchCommand, BadUsage) {
  CliRun shard = batch("u", "--shard 3/2");
  EXPECT_EQ(shard.status, 2);
  EXPECT_NE(shard.err.find("--shard 3/2: give I/N with 0 <= I < N"), std::string::npos) << shard.err;
  CliRun missing = batch("u", "", (root_ / "none.csv").string());
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("none.csv: manifest not found"), std::string::npos) << missing.err;
  const std::string header = write("header.csv", "audio,colour\nspeech/s1.wav,red\n");
  CliRun column = batch("u", "", header);
  EXPECT_EQ(column.status, 1);
  EXPECT_NE(column.err.find("header.csv: unknown column 'colour'"), std::string::npos) << column.err;
  EXPECT_FALSE(fs::exists(root_ / "u" / "0001.mp4"));
}
