// `phonoscope export` as a user runs it, each format read back by a reader that shares no
// code with the exporter: Python's json and csv modules (check_tracks.py), a Rhubarb and
// Moho re-import (read_rhubarb.py), the Khronos glTF validator (npm gltf-validator) and a
// GLB reader (read_glb.py). Rhubarb cues go through the speech map and come back out;
// the glTF morph blend is compared with the face model itself.
#include "face/character.h"
#include "face/face_model.h"
#include "test_head.h"
#include "common/frames.h"
#include "speechmap/speechmap.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace phonoscope {
namespace {

namespace fs = std::filesystem;
namespace common = phonoscope::common;
using nlohmann::json;

constexpr const char* kValidatorPackage = "gltf-validator@2.0.0-dev.3.10";

struct Result {
  int status = -1;
  std::string output;  // stdout and stderr
};

Result run(const std::string& command) {
  Result r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  while (size_t n = fread(buffer, 1, sizeof buffer, pipe)) r.output.append(buffer, n);
  int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string quote(const fs::path& p) { return "'" + p.string() + "'"; }

std::string readFile(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

void writeFile(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::string script(const char* name) {
  return std::string(PHONOSCOPE_PYTHON3) + " " + quote(fs::path(PHONOSCOPE_EXPORT_TESTS) / name);
}

// Tracks file text: the speech map's shape, with the viseme hint when given.
std::string tracksText(const speechmap::FrameTracks& tracks, const std::vector<std::string>& visemes = {}) {
  json doc = json::parse(speechmap::formatFrameTracks(tracks));
  if (!visemes.empty()) doc["visemes"] = visemes;
  return doc.dump();
}

class ExportCli : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(std::string(PHONOSCOPE_PYTHON3).find("NOTFOUND"), std::string::npos) << "python3 not found";
    dir_ = fs::temp_directory_path() /
           ("phonoscope_export_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
            "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path path(const std::string& name) const { return dir_ / name; }

  Result exportTo(const fs::path& tracks, const std::string& format, const fs::path& out,
                  const std::string& extra = "") {
    return run(std::string(PHONOSCOPE_CLI) + " --quiet export " + quote(tracks) + " --format " + format +
               " -o " + quote(out) + " " + extra);
  }

  // Rigs the head file `mesh` (in this test's folder) from its own landmarks, exports a jaw
  // track through it to `glb` and reads that into `out`; `to_face` gets the character file's
  // similarity (the head's frame to the face frame, mm).
  void rigAndExport(const std::string& mesh, const test::TestHead& head, const std::vector<double>& jaw,
                    const std::string& glb, tinygltf::Model& out, face::Similarity& to_face) {
    json landmarks = json::object();
    for (const auto& [name, p] : head.landmarks) landmarks["landmarks"][name] = {p.x(), p.y(), p.z()};
    writeFile(path("landmarks.json"), landmarks.dump());
    const fs::path character = path(mesh + ".character.json");
    Result rigged = run(std::string(PHONOSCOPE_CLI) + " --quiet rig " + quote(path(mesh)) + " --landmarks " +
                        quote(path("landmarks.json")) + " -o " + quote(character));
    ASSERT_EQ(rigged.status, 0) << rigged.output;
    speechmap::FrameTracks tracks{25, int(jaw.size()), "fitted", {}, {}, {}, {}};
    tracks.tracks["jaw"] = jaw;
    writeFile(path("tracks.json"), tracksText(tracks));
    Result exported = exportTo(path("tracks.json"), "gltf", path(glb), "--character " + quote(character));
    ASSERT_EQ(exported.status, 0) << exported.output;
    tinygltf::TinyGLTF loader;
    std::string error, warning;
    ASSERT_TRUE(loader.LoadBinaryFromFile(&out, &error, &warning, path(glb).string())) << error;
    const json file = json::parse(readFile(character));
    to_face.scale = file["to_face"]["scale"].get<double>();
    to_face.shift = face::Vec3(file["to_face"]["shift"][0].get<double>(), file["to_face"]["shift"][1].get<double>(),
                               file["to_face"]["shift"][2].get<double>());
  }

  // Per-frame shapes of a Rhubarb TSV/JSON/XML or Moho file, re-imported by read_rhubarb.py.
  json reimport(const fs::path& file, const std::string& format, double fps, int frames,
                const std::string& names = "") {
    fs::path out = path(file.filename().string() + ".shapes.json");
    Result r = run(script("read_rhubarb.py") + " " + quote(file) + " " + format + " " + std::to_string(fps) +
                   " " + std::to_string(frames) + " " + quote(out) + " " + names);
    EXPECT_EQ(r.status, 0) << format << ": " << r.output;
    return r.status == 0 ? json::parse(readFile(out)) : json();
  }

  fs::path dir_;
};

speechmap::FrameTracks wavyTracks(double fps, int frames) {
  speechmap::FrameTracks t{fps, frames, "phonetic", {}, {}, {}, {}};
  for (const char* name : {"risorius_l", "jaw", "orbicularis_oris"})
    for (int f = 0; f < frames; ++f)
      t.tracks[name].push_back(0.5 + 0.5 * std::sin(0.37 * f + std::string(name).size()));
  return t;
}

TEST_F(ExportCli, TensionTracksReadBackByPythonJsonAndCsv) {
  speechmap::FrameTracks tracks = wavyTracks(30, 40);
  std::vector<std::string> visemes(40, "AA");
  visemes[7] = "F";
  writeFile(path("plain.json"), tracksText(tracks));
  writeFile(path("hinted.json"), tracksText(tracks, visemes));
  // The renderer's shape, with a parameter absent from the first frame (rest there).
  writeFile(path("frames.json"), R"({"fps":24,"frames":[{"jaw":0.25},{"jaw":0.5,"risorius_r":0.125},{"jaw":1}]})");
  for (const char* input : {"plain.json", "hinted.json", "frames.json"})
    for (const char* format : {"json", "tsv", "csv"}) {
      fs::path out = path(std::string(input) + "." + format);
      Result r = exportTo(path(input), format, out);
      ASSERT_EQ(r.status, 0) << r.output;
      Result check = run(script("check_tracks.py") + " " + quote(path(input)) + " " + quote(out) + " " + format);
      EXPECT_EQ(check.status, 0) << input << " as " << format << ": " << check.output;
    }
  // The check itself fails on a changed value (it is not vacuous).
  std::string csv = readFile(path("frames.json.csv"));
  ASSERT_NE(csv.find(",0.25,"), std::string::npos) << csv;
  csv.replace(csv.find(",0.25,"), 6, ",0.26,");
  writeFile(path("changed.csv"), csv);
  EXPECT_EQ(run(script("check_tracks.py") + " " + quote(path("frames.json")) + " " + quote(path("changed.csv")) +
                " csv").status, 1);
}

// Rhubarb cues -> speech map phonetic keys -> tracks -> Rhubarb cues: at every cue's
// centre, where the speech map keys the shape's viseme preset, the exported shape must be
// the original one; TSV, JSON and Moho must agree frame by frame.
struct Cue {
  double start_s, end_s;
  char shape;
};
const std::vector<Cue> kCues = {{0.00, 0.20, 'X'}, {0.20, 0.36, 'A'}, {0.36, 0.56, 'D'}, {0.56, 0.72, 'B'},
                                {0.72, 0.92, 'F'}, {0.92, 1.12, 'C'}, {1.12, 1.28, 'G'}, {1.28, 1.48, 'E'},
                                {1.48, 1.64, 'H'}, {1.64, 1.80, 'A'}, {1.80, 2.20, 'X'}};

speechmap::FrameTracks tracksFromCues(double fps, std::vector<std::string>& visemes) {
  json cues = json::array();
  for (const Cue& c : kCues) cues.push_back({{"start", c.start_s}, {"end", c.end_s}, {"value", std::string(1, c.shape)}});
  auto phones = speechmap::parseRhubarbJson(json{{"mouthCues", cues}}.dump(), "cues");
  speechmap::PhoneticOptions options;
  options.lead_frames = 0;  // keys on the cues' own frames
  int frames = common::frameCount(kCues.back().end_s, fps);
  auto keys = speechmap::phoneticTracks(phones, speechmap::defaultVisemeTable(), fps, frames, options);
  visemes.assign(frames, "");
  for (int f = 0; f < frames; ++f)
    for (const Cue& c : kCues)
      if (f / fps >= c.start_s - 1e-9 && f / fps < c.end_s - 1e-9 && c.shape != 'X')
        visemes[f] = std::string("rhubarb:") + c.shape;
  return speechmap::sampleTracks(keys, fps, frames, "phonetic");
}

void expectShapesAtCueCentres(const std::string& shapes, double fps, bool hinted, const std::string& what) {
  for (const Cue& c : kCues) {
    int centre = int(std::lround(0.5 * (c.start_s + c.end_s) * fps));
    ASSERT_LT(centre, int(shapes.size()));
    char expected = c.shape;
    if (!hinted && (expected == 'G' || expected == 'H')) continue;
    EXPECT_EQ(shapes[centre], expected) << what << ": cue at " << c.start_s << " s, frame " << centre
                                        << ", shapes " << shapes;
  }
  if (!hinted) {
    EXPECT_EQ(shapes.find_first_of("GH"), std::string::npos) << what << ": " << shapes;
  }
}

TEST_F(ExportCli, RhubarbCuesSurviveTheRoundTripThroughTheSpeechMap) {
  const double fps = 25;
  std::vector<std::string> visemes;
  speechmap::FrameTracks tracks = tracksFromCues(fps, visemes);
  writeFile(path("hinted.json"), tracksText(tracks, visemes));
  writeFile(path("plain.json"), tracksText(tracks));
  for (bool hinted : {true, false}) {
    fs::path input = path(hinted ? "hinted.json" : "plain.json");
    std::string prefix = hinted ? "hinted" : "plain";
    std::map<std::string, std::string> shapes;
    for (const char* format : {"rhubarb-tsv", "rhubarb-json", "rhubarb-xml", "moho"}) {
      fs::path out = path(prefix + "." + format);
      Result r = exportTo(input, format, out, "--sound-file dialogue.wav");
      ASSERT_EQ(r.status, 0) << r.output;
      json back = reimport(out, format, fps, tracks.frame_count);
      ASSERT_TRUE(back.is_object());
      shapes[format] = back["shapes"];
      expectShapesAtCueCentres(shapes[format], fps, hinted, prefix + " " + format);
      if (std::string(format) == "rhubarb-json") {
        EXPECT_EQ(back["metadata"]["soundFile"], "dialogue.wav");
        EXPECT_NEAR(back["metadata"]["duration"].get<double>(), kCues.back().end_s, 0.005);
      }
      if (std::string(format) == "rhubarb-xml") {
        EXPECT_EQ(back["metadata"]["soundFile"], "dialogue.wav");
      }
    }
    EXPECT_EQ(shapes["rhubarb-tsv"], shapes["rhubarb-json"]) << prefix;
    EXPECT_EQ(shapes["rhubarb-tsv"], shapes["rhubarb-xml"]) << prefix;
    EXPECT_EQ(shapes["rhubarb-tsv"], shapes["moho"]) << prefix;
    int agree = 0;  // for the record: agreement over all frames, transitions included
    for (int f = 0; f < tracks.frame_count; ++f)
      for (const Cue& c : kCues)
        if (f / fps >= c.start_s - 1e-9 && f / fps < c.end_s - 1e-9) agree += shapes["rhubarb-tsv"][f] == c.shape;
    std::printf("%s: exported %s, %d of %d frames equal the source cues\n", prefix.c_str(),
                shapes["rhubarb-tsv"].c_str(), agree, tracks.frame_count);
  }
}

TEST_F(ExportCli, MohoSwitchDataAtAChosenFrameRate) {
  std::vector<std::string> visemes;
  speechmap::FrameTracks tracks = tracksFromCues(25, visemes);
  writeFile(path("tracks.json"), tracksText(tracks, visemes));
  for (double fps : {24.0, 30.0}) {
    fs::path out = path("moho" + std::to_string(int(fps)) + ".dat");
    Result r = exportTo(path("tracks.json"), "moho", out, "--fps " + std::to_string(fps));
    ASSERT_EQ(r.status, 0) << r.output;
    int frames = common::frameCount(kCues.back().end_s, fps);
    json back = reimport(out, "moho", fps, frames);
    ASSERT_TRUE(back.is_object());
    expectShapesAtCueCentres(back["shapes"], fps, true, "moho at " + std::to_string(fps));
  }
}

TEST_F(ExportCli, ExtendedShapesAndPrestonBlairNamesAsRhubarbHasThem) {
  const double fps = 25;
  std::vector<std::string> visemes;
  speechmap::FrameTracks tracks = tracksFromCues(fps, visemes);
  writeFile(path("hinted.json"), tracksText(tracks, visemes));
  ASSERT_EQ(exportTo(path("hinted.json"), "rhubarb-tsv", path("all.tsv")).status, 0);
  const std::string all = reimport(path("all.tsv"), "rhubarb-tsv", fps, tracks.frame_count)["shapes"];
  ASSERT_NE(all.find_first_of("GHX"), std::string::npos) << all;

  // Without the extended shapes: X is A (closed), G and H keep the shape measured.
  ASSERT_EQ(exportTo(path("hinted.json"), "rhubarb-tsv", path("basic.tsv"), "--shapes ''").status, 0);
  const std::string basic = readFile(path("basic.tsv"));
  EXPECT_EQ(basic.substr(basic.size() - 3), "\tA\n") << "the closing line holds A: " << basic;
  for (char s : std::string("GHX")) EXPECT_EQ(basic.find(std::string("\t") + s), std::string::npos) << basic;
  ASSERT_EQ(exportTo(path("hinted.json"), "rhubarb-tsv", path("gx.tsv"), "--shapes GX").status, 0);
  const std::string gx = reimport(path("gx.tsv"), "rhubarb-tsv", fps, tracks.frame_count)["shapes"];
  EXPECT_NE(gx.find('G'), std::string::npos);
  EXPECT_EQ(gx.find('H'), std::string::npos) << gx;

  // Preston Blair's names: the same switches under Moho's and Papagayo's names.
  ASSERT_EQ(exportTo(path("hinted.json"), "moho", path("letters.dat")).status, 0);
  ASSERT_EQ(exportTo(path("hinted.json"), "moho", path("blair.dat"), "--shape-names preston-blair").status, 0);
  EXPECT_NE(readFile(path("blair.dat")).find(" MBP\n"), std::string::npos);
  EXPECT_EQ(reimport(path("blair.dat"), "moho", fps, tracks.frame_count, "preston-blair")["shapes"],
            reimport(path("letters.dat"), "moho", fps, tracks.frame_count)["shapes"]);

  EXPECT_EQ(exportTo(path("hinted.json"), "rhubarb-tsv", path("q.tsv"), "--shapes GQ").status, 2);
  EXPECT_EQ(exportTo(path("hinted.json"), "rhubarb-tsv", path("q.tsv"), "--shape-names preston-blair").status, 2);
}

TEST_F(ExportCli, TheSoundFileIsTheOneTheTracksWereSyncedTo) {
  json doc = json::parse(tracksText(wavyTracks(25, 10)));
  doc["sound_file"] = "/takes/scene 3/take.wav";
  writeFile(path("tracks.json"), doc.dump());
  ASSERT_EQ(exportTo(path("tracks.json"), "rhubarb-json", path("cues.json")).status, 0);
  EXPECT_EQ(json::parse(readFile(path("cues.json")))["metadata"]["soundFile"], "/takes/scene 3/take.wav");
  ASSERT_EQ(exportTo(path("tracks.json"), "rhubarb-xml", path("cues.xml"), "--sound-file 'a&b.wav'").status, 0);
  EXPECT_EQ(reimport(path("cues.xml"), "rhubarb-xml", 25, 10)["metadata"]["soundFile"], "a&b.wav");
}

// The cues' sync exported as ARKit weights (Live Link Face CSV and JSON) and Oculus
// visemes, read back by Python (check_blendshapes.py): the formats hold, the two ARKit files
// agree, and each cue's centre shows its shape: closures close the lips (mouthClose, not
// jawOpen, carries no weight there; PP leads the visemes), D opens the jaw (aa), F rounds
// (mouthPucker or mouthFunnel; ou), G is FF, H is nn.
TEST_F(ExportCli, ArkitWeightsAndOculusVisemesFollowTheCues) {
  const double fps = 25;
  std::vector<std::string> visemes;
  speechmap::FrameTracks tracks = tracksFromCues(fps, visemes);
  writeFile(path("hinted.json"), tracksText(tracks, visemes));
  for (const char* format : {"arkit", "arkit-json", "visemes"})
    ASSERT_EQ(exportTo(path("hinted.json"), format, path(std::string("out.") + format)).status, 0) << format;
  Result check = run(script("check_blendshapes.py") + " " + quote(path("out.arkit")) + " " +
                     quote(path("out.arkit-json")) + " " + quote(path("out.visemes")) + " 25 " + quote(path("bs.json")));
  ASSERT_EQ(check.status, 0) << check.output;
  const json back = json::parse(readFile(path("bs.json")));
  auto top = [](const json& weights) {
    std::string best;
    for (const auto& [name, w] : weights.items())
      if (best.empty() || w.get<double>() > weights[best].get<double>()) best = name;
    return best;
  };
  const std::map<char, std::string> leading = {{'A', "PP"}, {'D', "aa"}, {'F', "ou"}, {'G', "FF"}, {'H', "nn"}, {'X', "sil"}};
  for (const Cue& c : kCues) {
    const int centre = int(std::lround(0.5 * (c.start_s + c.end_s) * fps));
    const json& arkit = back["arkit"][centre];
    if (leading.count(c.shape)) {
      EXPECT_EQ(top(back["visemes"][centre]), leading.at(c.shape)) << c.shape;
    }
    if (c.shape == 'D') {
      EXPECT_GT(arkit["jawOpen"].get<double>(), 0.3) << arkit.dump();
    }
    if (c.shape == 'A' || c.shape == 'X') {
      EXPECT_LT(arkit["jawOpen"].get<double>(), 0.02) << arkit.dump();
    }
    if (c.shape == 'F') {
      EXPECT_GT(arkit["mouthPucker"].get<double>() + arkit["mouthFunnel"].get<double>(), 0.5) << arkit.dump();
    }
  }
  const double worst = back["fit"]["rms_mm_max"];
  std::printf("ARKit fit over %zu frames: median %.3f mm, worst %.3f mm RMS over the mouth points\n",
              back["fit_rms_mm"].size(), back["fit"]["rms_mm_median"].get<double>(), worst);
  EXPECT_LT(worst, 1.25) << "the stated error";
}

// The validator, installed into the build folder on first use (npm, pinned version).
std::string validatorDir(std::string& problem) {
  fs::path dir = PHONOSCOPE_EXPORT_TOOLS;
  if (fs::exists(dir / "node_modules/gltf-validator/package.json")) return dir.string();
  if (std::string(PHONOSCOPE_NPM).find("NOTFOUND") != std::string::npos) {
    problem = "npm not found (scripts/deps.sh installs nodejs and npm)";
    return "";
  }
  fs::create_directories(dir);
  Result r = run("flock " + quote(dir / ".lock") + " " + PHONOSCOPE_NPM + " install --prefix " + quote(dir) +
                 " --no-audit --no-fund --loglevel=error " + kValidatorPackage);
  if (r.status != 0 || !fs::exists(dir / "node_modules/gltf-validator/package.json")) {
    problem = "npm install " + std::string(kValidatorPackage) + " failed: " + r.output;
    return "";
  }
  return dir.string();
}

double maxDistance_mm(const json& blend, const face::TriangleMesh& exact) {
  double worst = 0;
  for (size_t i = 0; i < exact.positions.size(); ++i) {
    glm::vec3 d = glm::vec3(blend[i][0].get<float>(), blend[i][1].get<float>(), blend[i][2].get<float>()) -
                  exact.positions[i];
    worst = std::max(worst, double(std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z)));
  }
  return worst;
}

// Validator counts from validate_gltf.js; fails the test when it could not run.
// The characters' test head: a 6-sample mouth ring and lip patches, `face_width` times the
// default's width, without teeth or cavity (test_head.h).
test::TestHead coarseHead(double face_width = 1) {
  face::HeadOptions options;
  options.mouth_ring_samples = 6;
  options.proportions.face_width = face_width;
  return test::headWithoutMouthInterior(options, 6);
}

void expectValid(const fs::path& glb, const std::string& validator) {
  Result v = run(std::string(PHONOSCOPE_NODE) + " " + quote(fs::path(PHONOSCOPE_EXPORT_TESTS) / "validate_gltf.js") +
                 " " + quote(validator) + " " + quote(glb));
  ASSERT_EQ(v.status, 0) << v.output;
  std::printf("%s: %s", glb.filename().c_str(), v.output.c_str());
  int errors = -1, warnings = -1, infos = -1, hints = -1;
  size_t at = v.output.find("errors ");
  ASSERT_NE(at, std::string::npos) << v.output;
  ASSERT_EQ(std::sscanf(v.output.c_str() + at, "errors %d warnings %d infos %d hints %d", &errors, &warnings,
                        &infos, &hints), 4);
  EXPECT_EQ(errors, 0) << v.output;
  EXPECT_EQ(warnings, 0) << v.output;
}

TEST_F(ExportCli, GltfPassesTheKhronosValidatorAndItsMorphBlendFollowsTheFaceModel) {
  std::string problem;
  std::string validator = validatorDir(problem);
  ASSERT_FALSE(validator.empty()) << "glTF validator unavailable: " << problem;
  ASSERT_EQ(std::string(PHONOSCOPE_NODE).find("NOTFOUND"), std::string::npos) << "node not found";

  speechmap::FrameTracks tracks{24, 8, "fitted", {}, {}, {}, {}};
  const std::vector<face::Pose> poses = {
      {},
      {{"jaw", 1.0}},
      {{"orbicularis_oris", 1.0}},
      {{"jaw", 0.3}, {"orbicularis_oris", 0.4}, {"risorius_l", 0.5}},
      {{"zygomatic_major_l", 0.7}, {"zygomatic_major_r", 0.7}, {"jaw", 0.15}},
      {{"blink", 0.5}},
      {{"jaw", 0.5}},
      {}};
  for (const char* name : {"jaw", "orbicularis_oris", "risorius_l", "zygomatic_major_l", "zygomatic_major_r", "blink"})
    for (const face::Pose& p : poses) tracks.tracks[name].push_back(p.count(name) ? p.at(name) : 0.0);
  writeFile(path("tracks.json"), tracksText(tracks));
  const face::FaceModel face = face::defaultFace();
  const face::TriangleMesh rest = face::poseMesh(face, {});

  // One target per parameter: exact where one parameter is at 0 or 1 (the targets
  // themselves), within the reported figure elsewhere. Four in-betweens for the bending
  // parameters (jaw, blink) make the half-way frames exact as well.
  for (int inBetweens : {1, 4}) {
    fs::path glb = path("face" + std::to_string(inBetweens) + ".glb");
    Result r = exportTo(path("tracks.json"), "gltf", glb, "--in-betweens " + std::to_string(inBetweens));
    ASSERT_EQ(r.status, 0) << r.output;
    std::printf("%s: %zu bytes for %d frames\n", glb.filename().c_str(), size_t(fs::file_size(glb)),
                tracks.frame_count);
    expectValid(glb, validator);

    // Read back: targets, times and weights against the tracks (in the script), then the
    // blend of each frame against the face model posed with that frame's tensions.
    fs::path readout = path("glb" + std::to_string(inBetweens) + ".json");
    Result g = run(script("read_glb.py") + " " + quote(glb) + " " + quote(path("tracks.json")) + " " +
                   quote(readout) + " 0 1 2 3 4 5 6 7");
    ASSERT_EQ(g.status, 0) << g.output;
    json back = json::parse(readFile(readout));
    EXPECT_EQ(back["vertices"].get<size_t>(), rest.positions.size());
    EXPECT_EQ(back["triangles"].get<size_t>(), rest.triangles.size());
    EXPECT_EQ(back["targets"].size(), inBetweens == 1 ? tracks.tracks.size() : tracks.tracks.size() + 2 * 3)
        << back["targets"].dump();
    const double reported = back["extras"]["phonoscope"]["linearisation_max_mm"].get<double>();
    const std::set<int> exact = inBetweens == 1 ? std::set<int>{0, 1, 2, 7} : std::set<int>{0, 1, 2, 5, 6, 7};
    double worstOther = 0;
    for (int f = 0; f < tracks.frame_count; ++f) {
      double d = maxDistance_mm(back["blend_mm"][std::to_string(f)], face::poseMesh(face, poses[f]));
      std::printf("  frame %d: morph blend within %.4f mm of the face model\n", f, d);
      if (exact.count(f)) {
        EXPECT_LT(d, 0.005) << "frame " << f;
      } else {
        worstOther = std::max(worstOther, d);
        EXPECT_LE(d, reported + 0.002) << "frame " << f;
      }
    }
    EXPECT_NEAR(reported, worstOther, 0.002) << "the file's linearisation figure is the measured one";
  }
}

// ARKit-named morph targets: the file validates, its 52 targets are ARKit's names, its
// weights those the ARKit JSON export solves, and its blend follows the face model within
// the figure the file reports.
TEST_F(ExportCli, GltfWithArkitNamedTargetsValidatesAndFollowsTheFaceModel) {
  std::string problem;
  std::string validator = validatorDir(problem);
  ASSERT_FALSE(validator.empty()) << "glTF validator unavailable: " << problem;
  const std::vector<face::Pose> poses = {{},
                                         {{"jaw", 1.0}},
                                         {{"jaw", 0.3}, {"orbicularis_oris", 0.6}},
                                         {{"zygomatic_major_l", 0.8}, {"jaw", 0.1}},
                                         {{"blink", 1.0}, {"corrugator_l", 0.5}},
                                         {{"jaw", 0.5}}};
  speechmap::FrameTracks tracks{25, int(poses.size()), "fitted", {}, {}, {}, {}};
  for (const char* name : {"jaw", "orbicularis_oris", "zygomatic_major_l", "blink", "corrugator_l"})
    for (const face::Pose& p : poses) tracks.tracks[name].push_back(p.count(name) ? p.at(name) : 0.0);
  writeFile(path("tracks.json"), tracksText(tracks));
  ASSERT_EQ(exportTo(path("tracks.json"), "gltf", path("arkit.glb"), "--names arkit").status, 0);
  ASSERT_EQ(exportTo(path("tracks.json"), "arkit-json", path("weights.json")).status, 0);
  expectValid(path("arkit.glb"), validator);
  Result g = run(script("read_glb.py") + " " + quote(path("arkit.glb")) + " " + quote(path("weights.json")) + " " +
                 quote(path("glb.json")) + " 0 1 2 3 4 5");
  ASSERT_EQ(g.status, 0) << g.output;
  const json back = json::parse(readFile(path("glb.json")));
  EXPECT_EQ(back["targets"].size(), 52u);
  const double reported = back["extras"]["phonoscope"]["linearisation_max_mm"].get<double>();
  const face::FaceModel face = face::defaultFace();
  double worst = 0;
  for (int f = 0; f < tracks.frame_count; ++f) {
    const double d = maxDistance_mm(back["blend_mm"][std::to_string(f)], face::poseMesh(face, poses[f]));
    std::printf("  frame %d: ARKit blend within %.3f mm of the face model\n", f, d);
    worst = std::max(worst, d);
    if (f < 2) {
      EXPECT_LT(d, 0.005) << "rest and jawOpen are targets themselves";
    }
  }
  EXPECT_NEAR(reported, worst, 0.002) << "the file's figure is the measured one";
  EXPECT_EQ(exportTo(path("tracks.json"), "gltf", path("x.glb"), "--names arkit --in-betweens 2").status, 2);
  EXPECT_EQ(exportTo(path("tracks.json"), "csv", path("x.csv"), "--names arkit").status, 2);
}

// A character (a head at another density and shape, without teeth or cavity, rigged from its
// landmarks by `phonoscope rig`) exported: the file validates, carries the character's mesh
// (its own vertices first, then the added teeth and cavity) and its blend follows
// face::poseCharacter within the figure the file reports.
TEST_F(ExportCli, GltfOfACharacterValidatesAndFollowsTheCharacter) {
  std::string problem;
  std::string validator = validatorDir(problem);
  ASSERT_FALSE(validator.empty()) << "glTF validator unavailable: " << problem;
  const test::TestHead head = coarseHead(1.1);
  face::writeMesh(head.mesh, path("head.obj").string());
  json landmarks = json::object();
  for (const auto& [name, p] : head.landmarks) landmarks["landmarks"][name] = {p.x(), p.y(), p.z()};
  writeFile(path("landmarks.json"), landmarks.dump());
  Result rigged = run(std::string(PHONOSCOPE_CLI) + " --quiet rig " + quote(path("head.obj")) + " --landmarks " +
                      quote(path("landmarks.json")) + " -o " + quote(path("head.character.json")));
  ASSERT_EQ(rigged.status, 0) << rigged.output;
  const face::Character character = face::readCharacter(path("head.character.json").string());

  const std::vector<face::Pose> poses = {{}, {{"jaw", 1.0}}, {{"jaw", 0.4}, {"orbicularis_oris", 0.5}}, {}};
  speechmap::FrameTracks tracks{25, int(poses.size()), "fitted", {}, {}, {}, {}};
  for (const char* name : {"jaw", "orbicularis_oris"})
    for (const face::Pose& p : poses) tracks.tracks[name].push_back(p.count(name) ? p.at(name) : 0.0);
  writeFile(path("tracks.json"), tracksText(tracks));
  ASSERT_EQ(exportTo(path("tracks.json"), "gltf", path("character.glb"),
                     "--character " + quote(path("head.character.json"))).status, 0);
  expectValid(path("character.glb"), validator);
  Result g = run(script("read_glb.py") + " " + quote(path("character.glb")) + " " + quote(path("tracks.json")) + " " +
                 quote(path("glb.json")) + " 0 1 2 3");
  ASSERT_EQ(g.status, 0) << g.output;
  const json back = json::parse(readFile(path("glb.json")));
  const face::TriangleMesh rest = face::poseCharacter(character, {});
  EXPECT_EQ(back["vertices"].get<size_t>(), rest.positions.size());
  EXPECT_GT(rest.positions.size(), head.mesh.positions.size()) << "teeth and cavity added";
  const double reported = back["extras"]["phonoscope"]["linearisation_max_mm"].get<double>();
  for (int f = 0; f < tracks.frame_count; ++f) {
    const double d = maxDistance_mm(back["blend_mm"][std::to_string(f)], face::poseCharacter(character, poses[f]));
    if (f < 2) {
      EXPECT_LT(d, 0.005) << "rest and jaw 1 are the face and a target";
    } else {
      EXPECT_LE(d, reported + 0.002) << "frame " << f;
    }
  }
  EXPECT_EQ(exportTo(path("tracks.json"), "csv", path("x.csv"), "--character " + quote(path("head.character.json")))
                .status,
            2);

  // The exported glTF is a head too: rigged again from its own front render, it keeps its
  // vertices (one mesh, its lips still parted) and finds the mouth behind them.
  Result again = run(std::string(PHONOSCOPE_CLI) + " --quiet rig " + quote(path("character.glb")) + " -o " +
                     quote(path("glb.character.json")));
  ASSERT_EQ(again.status, 0) << again.output;
  const face::Character fromGlb = face::readCharacter(path("glb.character.json").string());
  EXPECT_EQ(fromGlb.head.positions.size(), rest.positions.size());
  EXPECT_FALSE(fromGlb.added_cavity) << "the glTF brings the added cavity along";
  // The file holds the character in the face frame, in metres: 1000 but for the landmark
  // model's error on an untextured render (its mouth and eyes sit up to a tenth inward).
  EXPECT_NEAR(fromGlb.to_face.scale, 1000, 150) << "metres to millimetres";
}

// A textured head (the test head given planar UVs and one material whose base colour texture
// is a checker) read from its .glb, rigged and exported: the export validates and each of the
// head's vertices (matched by position) keeps its UV, its material keeps the base colour and
// the checker's pixels.
constexpr int kChecker = 64;
std::vector<unsigned char> checkerPixels() {
  std::vector<unsigned char> rgba;
  for (int y = 0; y < kChecker; ++y)
    for (int x = 0; x < kChecker; ++x) {
      const bool dark = ((x / 8) + (y / 8)) % 2;
      rgba.insert(rgba.end(), {static_cast<unsigned char>(dark ? 40 : 220), static_cast<unsigned char>(dark ? 30 : 200),
                               static_cast<unsigned char>(x * 4), 255});
    }
  return rgba;
}

template <typename T>
std::vector<T> accessorData(const tinygltf::Model& m, int index) {
  const tinygltf::Accessor& a = m.accessors.at(index);
  const tinygltf::BufferView& v = m.bufferViews.at(a.bufferView);
  const unsigned char* p = m.buffers.at(v.buffer).data.data() + v.byteOffset + a.byteOffset;
  std::vector<T> out(a.count);
  for (size_t i = 0; i < a.count; ++i) std::memcpy(&out[i], p + i * a.ByteStride(v), sizeof(T));
  return out;
}

// The head as a .glb whose vertices are split where corners' UVs differ (as glTF stores them).
void writeTexturedHead(const face::TriangleMesh& welded, const std::vector<glm::vec2>& corner_uvs, const fs::path& file) {
  face::TriangleMesh head;
  std::vector<glm::vec2> uvs;
  std::map<std::pair<unsigned, std::pair<float, float>>, unsigned> split;
  for (size_t t = 0; t < welded.triangles.size(); ++t) {
    glm::uvec3 tri;
    for (int c = 0; c < 3; ++c) {
      const glm::vec2 uv = corner_uvs[3 * t + c];
      auto [it, fresh] = split.emplace(std::make_pair(welded.triangles[t][c], std::make_pair(uv.x, uv.y)), unsigned(uvs.size()));
      if (fresh) head.positions.push_back(welded.positions[welded.triangles[t][c]]), uvs.push_back(uv);
      tri[c] = it->second;
    }
    head.triangles.push_back(tri);
  }
  tinygltf::Model m;
  tinygltf::Buffer buffer;
  auto view = [&](const void* data, size_t bytes) {
    tinygltf::BufferView v;
    v.buffer = 0, v.byteOffset = buffer.data.size(), v.byteLength = bytes;
    buffer.data.insert(buffer.data.end(), static_cast<const unsigned char*>(data), static_cast<const unsigned char*>(data) + bytes);
    m.bufferViews.push_back(v);
    return int(m.bufferViews.size()) - 1;
  };
  auto accessor = [&](int v, int component, int type, size_t count) {
    tinygltf::Accessor a;
    a.bufferView = v, a.componentType = component, a.type = type, a.count = count;
    m.accessors.push_back(a);
    return int(m.accessors.size()) - 1;
  };
  glm::vec3 lo, hi;
  face::bounds(head, lo, hi);
  tinygltf::Primitive p;
  p.attributes["POSITION"] = accessor(view(head.positions.data(), head.positions.size() * 12), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                      TINYGLTF_TYPE_VEC3, head.positions.size());
  m.accessors.back().minValues = {lo.x, lo.y, lo.z}, m.accessors.back().maxValues = {hi.x, hi.y, hi.z};
  p.attributes["TEXCOORD_0"] = accessor(view(uvs.data(), uvs.size() * 8), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, uvs.size());
  p.indices = accessor(view(head.triangles.data(), head.triangles.size() * 12), TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                       TINYGLTF_TYPE_SCALAR, head.triangles.size() * 3);
  p.material = 0, p.mode = TINYGLTF_MODE_TRIANGLES;
  m.buffers.push_back(buffer);
  tinygltf::Image image;
  image.width = image.height = kChecker, image.component = 4, image.bits = 8, image.pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  image.image = checkerPixels(), image.mimeType = "image/png", image.name = "checker";
  m.images.push_back(image);
  m.textures.push_back(tinygltf::Texture());
  m.textures[0].source = 0;
  tinygltf::Material material;
  material.name = "checker skin";
  material.pbrMetallicRoughness.baseColorFactor = {0.9, 0.8, 0.7, 1.0};
  material.pbrMetallicRoughness.baseColorTexture.index = 0;
  material.pbrMetallicRoughness.metallicFactor = 0, material.pbrMetallicRoughness.roughnessFactor = 0.5;
  m.materials.push_back(material);
  m.meshes.push_back(tinygltf::Mesh());
  m.meshes[0].primitives.push_back(p);
  m.nodes.push_back(tinygltf::Node());
  m.nodes[0].mesh = 0;
  m.scenes.push_back(tinygltf::Scene());
  m.scenes[0].nodes = {0};
  m.defaultScene = 0;
  m.asset.version = "2.0";
  tinygltf::TinyGLTF writer;
  ASSERT_TRUE(writer.WriteGltfSceneToFile(&m, file.string(), true, true, false, true));
}

TEST_F(ExportCli, GltfOfATexturedCharacterKeepsItsUvsMaterialAndImage) {
  std::string problem;
  std::string validator = validatorDir(problem);
  ASSERT_FALSE(validator.empty()) << "glTF validator unavailable: " << problem;
  const test::TestHead head = coarseHead();
  glm::vec3 lo, hi;
  face::bounds(head.mesh, lo, hi);
  // Planar UVs, per corner, with no seam: the head is stored in one piece.
  std::vector<glm::vec2> uvs;
  for (const glm::uvec3& t : head.mesh.triangles)
    for (int c = 0; c < 3; ++c) {
      const glm::vec3& p = head.mesh.positions[t[c]];
      uvs.emplace_back((p.x - lo.x) / (hi.x - lo.x), (hi.y - p.y) / (hi.y - lo.y));
    }
  writeTexturedHead(head.mesh, uvs, path("head.glb"));
  tinygltf::Model out;
  face::Similarity to_face;
  ASSERT_NO_FATAL_FAILURE(rigAndExport("head.glb", head, {0.0, 1.0, 0.3}, "character.glb", out, to_face));
  expectValid(path("character.glb"), validator);
  ASSERT_EQ(out.meshes.size(), 1u);
  const tinygltf::Primitive& first = out.meshes[0].primitives.at(0);
  ASSERT_TRUE(first.attributes.count("TEXCOORD_0"));
  const auto positions = accessorData<glm::vec3>(out, first.attributes.at("POSITION"));
  const auto texcoords = accessorData<glm::vec2>(out, first.attributes.at("TEXCOORD_0"));
  ASSERT_EQ(texcoords.size(), positions.size());
  // The character file's similarity carries the head into the face frame (mm); glTF is in metres.
  // Every corner of the head: an exported vertex where the similarity puts it, with its UV.
  double worst_position = 0, worst_uv = 0;
  std::set<std::pair<unsigned, std::pair<float, float>>> corners;
  for (size_t t = 0; t < head.mesh.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c) corners.insert({head.mesh.triangles[t][c], {uvs[3 * t + c].x, uvs[3 * t + c].y}});
  for (const auto& [v, uv] : corners) {
    const glm::vec3& p = head.mesh.positions[v];
    const face::Vec3 q = to_face(face::Vec3(p.x, p.y, p.z)) * 0.001;
    double d = 1e300, e_uv = 1e300;
    for (size_t j = 0; j < positions.size(); ++j) {
      const double e = (face::Vec3(positions[j].x, positions[j].y, positions[j].z) - q).norm() * 1000;
      d = std::min(d, e);
      if (e < 0.01) e_uv = std::min(e_uv, double(glm::length(texcoords[j] - glm::vec2(uv.first, uv.second))));
    }
    worst_position = std::max(worst_position, d), worst_uv = std::max(worst_uv, e_uv);
  }
  std::printf("textured character: %zu corners of %zu head vertices matched within %.4f mm, UVs within %.2g; %zu vertices exported\n",
              corners.size(), head.mesh.positions.size(), worst_position, worst_uv, positions.size());
  EXPECT_LT(worst_position, 0.01) << "the head's vertices at rest are where the similarity puts them";
  EXPECT_LT(worst_uv, 1e-6) << "each corner keeps its UV";

  const tinygltf::Material* skin = nullptr;
  for (const tinygltf::Material& m : out.materials) skin = m.name == "checker skin" ? &m : skin;
  ASSERT_NE(skin, nullptr) << "the head's material is kept";
  const std::vector<double> colour = {0.9, 0.8, 0.7, 1.0};
  ASSERT_EQ(skin->pbrMetallicRoughness.baseColorFactor.size(), 4u);
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(skin->pbrMetallicRoughness.baseColorFactor[c], colour[c], 1e-6);
  EXPECT_NEAR(skin->pbrMetallicRoughness.roughnessFactor, 0.5, 1e-9);
  const int texture = skin->pbrMetallicRoughness.baseColorTexture.index;
  ASSERT_GE(texture, 0);
  const tinygltf::Image& image = out.images.at(out.textures.at(texture).source);
  EXPECT_GE(image.bufferView, 0) << "embedded in the .glb";
  EXPECT_EQ(image.width, kChecker);
  EXPECT_EQ(image.height, kChecker);
  EXPECT_EQ(image.image, checkerPixels()) << "the same image";
}

// A head with vertex colours of its own (an OBJ's "v x y z r g b", red rising across the
// face) rigged and exported: the export validates, each head vertex (matched by position)
// carries its colour decoded to linear light as COLOR_0, over the white vertex_colours
// material, and the added teeth and cavity are white (their materials' colours stand).
TEST_F(ExportCli, GltfOfAVertexColouredCharacterWritesItsColoursAsColor0) {
  std::string problem;
  std::string validator = validatorDir(problem);
  ASSERT_FALSE(validator.empty()) << "glTF validator unavailable: " << problem;
  const test::TestHead head = coarseHead();
  std::ostringstream obj;
  obj.precision(9);
  std::vector<glm::vec3> srgb;
  for (const glm::vec3& p : head.mesh.positions) {
    srgb.emplace_back(std::clamp(0.5f + p.x / 200, 0.f, 1.f), 0.4f, 0.3f);
    obj << "v " << p.x << ' ' << p.y << ' ' << p.z << ' ' << srgb.back().r << ' ' << srgb.back().g << ' ' << srgb.back().b << '\n';
  }
  for (const glm::uvec3& t : head.mesh.triangles) obj << "f " << t.x + 1 << ' ' << t.y + 1 << ' ' << t.z + 1 << '\n';
  writeFile(path("coloured.obj"), obj.str());
  tinygltf::Model out;
  face::Similarity to_face;
  ASSERT_NO_FATAL_FAILURE(rigAndExport("coloured.obj", head, {0.0, 1.0}, "coloured.glb", out, to_face));
  expectValid(path("coloured.glb"), validator);
  const tinygltf::Primitive& first = out.meshes.at(0).primitives.at(0);
  ASSERT_TRUE(first.attributes.count("COLOR_0"));
  const auto positions = accessorData<glm::vec3>(out, first.attributes.at("POSITION"));
  const auto colours = accessorData<glm::vec3>(out, first.attributes.at("COLOR_0"));
  ASSERT_EQ(colours.size(), positions.size());
  // The head's own vertices come first, in its order (no UVs: none split), then the added parts'.
  const size_t n = head.mesh.positions.size();
  ASSERT_GT(positions.size(), n);
  double worst = 0, worst_mm = 0;
  for (size_t v = 0; v < n; ++v) {
    const glm::vec3& p = head.mesh.positions[v];
    const face::Vec3 q = to_face(face::Vec3(p.x, p.y, p.z)) * 0.001;
    worst_mm = std::max(worst_mm, (face::Vec3(positions[v].x, positions[v].y, positions[v].z) - q).norm() * 1000);
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(colours[v][c] - face::srgbToLinear(srgb[v][c])));
  }
  EXPECT_LT(worst_mm, 0.01) << "the head's vertices, in order";
  EXPECT_LT(worst, 1e-5) << "each head vertex keeps its colour, in linear light";
  const size_t added = positions.size() - n;
  for (size_t j = n; j < positions.size(); ++j) EXPECT_EQ(colours[j], glm::vec3(1.f)) << "added vertex " << j;
  EXPECT_GT(added, 0u) << "the teeth and cavity are added";
  bool white = false;
  for (const tinygltf::Material& m : out.materials)
    white = white || (m.name == "vertex_colours" && m.pbrMetallicRoughness.baseColorFactor == std::vector<double>{1, 1, 1, 1});
  EXPECT_TRUE(white) << "the coloured head's triangles take a white material";
}

TEST_F(ExportCli, BadInputGetsAOneLineErrorAndWritesNothing) {
  writeFile(path("tracks.json"), tracksText(wavyTracks(25, 10)));
  auto oneLine = [](const Result& r) { return std::count(r.output.begin(), r.output.end(), '\n') == 1; };

  Result missing = exportTo(path("nope.json"), "csv", path("out.csv"));
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.output.find("nope.json"), std::string::npos) << missing.output;
  EXPECT_TRUE(oneLine(missing)) << missing.output;

  EXPECT_EQ(exportTo(path("tracks.json"), "fbx", path("out.fbx")).status, 2);
  for (const char* fps : {"0", "-25", "5000", "nan", "abc"}) {
    Result r = exportTo(path("tracks.json"), "moho", path("out.dat"), std::string("--fps ") + fps);
    EXPECT_EQ(r.status, 2) << fps << ": " << r.output;
  }
  EXPECT_EQ(exportTo(path("tracks.json"), "gltf", path("out.glb"), "--in-betweens 0").status, 2);
  EXPECT_EQ(exportTo(path("tracks.json"), "csv", path("out.csv"), "--in-betweens 2").status, 2);

  writeFile(path("broken.json"), "{\"fps\": 25, \"frames\": [");
  Result broken = exportTo(path("broken.json"), "tsv", path("out.tsv"));
  EXPECT_EQ(broken.status, 1);
  EXPECT_NE(broken.output.find("broken.json"), std::string::npos) << broken.output;
  EXPECT_TRUE(oneLine(broken)) << broken.output;

  writeFile(path("odd.json"), R"({"fps":25,"frames":[{"jaw":0.2,"nose_wiggle":0.5}]})");
  for (const char* format : {"rhubarb-tsv", "gltf"}) {
    Result odd = exportTo(path("odd.json"), format, path("odd.out"));
    EXPECT_EQ(odd.status, 1) << format;
    EXPECT_NE(odd.output.find("nose_wiggle"), std::string::npos) << odd.output;
    EXPECT_TRUE(oneLine(odd)) << odd.output;
  }

  // Nothing written by the failures above, no temporaries left.
  for (const auto& entry : fs::directory_iterator(dir_)) {
    std::string name = entry.path().filename().string();
    EXPECT_TRUE(name == "tracks.json" || name == "broken.json" || name == "odd.json") << name;
  }

  writeFile(path("kept.tsv"), "mine\n");
  Result exists = exportTo(path("tracks.json"), "tsv", path("kept.tsv"));
  EXPECT_EQ(exists.status, 1);
  EXPECT_NE(exists.output.find("--force"), std::string::npos) << exists.output;
  EXPECT_EQ(readFile(path("kept.tsv")), "mine\n");
  Result forced = run(std::string(PHONOSCOPE_CLI) + " --quiet --force export " + quote(path("tracks.json")) +
                      " --format tsv -o " + quote(path("kept.tsv")));
  EXPECT_EQ(forced.status, 0) << forced.output;
  EXPECT_EQ(readFile(path("kept.tsv")).rfind("frame\ttime_s\tjaw", 0), 0u);
  EXPECT_EQ(exportTo(path("tracks.json"), "csv", path("no/such/folder/out.csv")).status, 1);
}

}  // namespace
}  // namespace phonoscope
