#include "app/demo_dialogue.h"

#include "app/command.h"
#include "app/output.h"
#include "audio/audio.h"
#include "face/face_model.h"
#include "face/measurements.h"
#include "fitting/model_space.h"
#include "fitting/trace.h"
#include "speechmap/speechmap.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>

extern char** environ;

namespace phonoscope::app {

const char* const kDemoDialogue = "Bob, please move my blue map. Five wide boats wait by the pier.";

namespace {

namespace fs = std::filesystem;

// espeak-ng (the program Debian's espeak-ng package installs) speaks `text` into a WAV file.
void speak(const std::string& text, const fs::path& wav) {
  std::vector<std::string> args = {"espeak-ng", "-v", "en-us", "-s", "150", "-w", wav.string(), text};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, "espeak-ng", nullptr, nullptr, argv.data(), environ) != 0)
    throw std::runtime_error("espeak-ng: not installed (scripts/deps.sh installs it)");
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !fs::exists(wav))
    throw std::runtime_error("espeak-ng: could not speak the demo dialogue");
}

void stage(const char* name, const std::vector<std::string>& args, bool quiet) {
  auto start = std::chrono::steady_clock::now();
  if (runCommand(name, args) != 0) throw std::runtime_error(std::string("demo: the ") + name + " stage failed");
  if (!quiet)
    std::fprintf(stderr, "demo: %s done in %.2f s\n", name,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

// The actor's mouth on every frame of `tracks`, as keys in pixels of a 360 x 288 frontal
// camera (the GRID corpus frame), and the subset an animator would key: at the accents of
// the sound track and the opening extremes between them.
void writeActorKeys(const speechmap::FrameTracks& tracks, const fs::path& wav, const fs::path& all,
                    const fs::path& accents) {
  const face::Rig& rig = face::defaultRig();
  face::MouthModel model(rig);
  face::Camera camera;
  fitting::KeySet keys;
  keys.fps = tracks.fps;
  keys.image_width = 360, keys.image_height = 288;
  keys.source = "phonoscope demo: coarticulated actor";
  std::vector<double> opening;
  for (int f = 0; f < tracks.frame_count; ++f) {
    face::MouthMeasures m = face::measureMouth(model, speechmap::snapshot(tracks, f));
    fitting::MouthKey key = fitting::modelMouthKey(rig, m, camera);
    key.frame = f, key.time_s = f / tracks.fps;
    keys.keys.push_back(std::move(key));
    opening.push_back(m.height_mm);
  }
  writeTextOutput(all.string(), fitting::keysJsonText(keys), false);
  std::vector<int> accent_frames;
  for (const audio::Accent& a : audio::analyse(audio::readAudio(wav.string()), tracks.fps).accents)
    accent_frames.push_back(a.frame);
  fitting::KeySet chosen = keys;
  chosen.keys.clear();
  for (int f : fitting::keysAtAccents(accent_frames, opening)) chosen.keys.push_back(keys.keys[f]);
  writeTextOutput(accents.string(), fitting::keysJsonText(chosen), false);
}

}  // namespace

void writeDialogueDemo(const fs::path& folder, bool quiet) {
  auto at = [&](const char* name) { return (folder / name).string(); };
  speak(kDemoDialogue, at("dialogue.wav"));
  writeTextOutput(at("dialogue.txt"), std::string(kDemoDialogue) + "\n", false);
  const std::string wav = at("dialogue.wav"), text = at("dialogue.txt");
  stage("sync", {wav, "--transcript", text, "--coarticulation", "--articulation", "0.85", "--lead", "0",
                 "-o", at("actor.json")}, quiet);
  writeActorKeys(speechmap::readFrameTracks(at("actor.json")), wav, at("actor.keys.json"), at("accents.keys.json"));
  fs::remove(at("actor.json"));
  stage("sync", {wav, "--keys", at("accents.keys.json"), "-o", at("fitted.json")}, quiet);
  stage("sync", {wav, "--transcript", text, "-o", at("phonetic.json")}, quiet);
  stage("compare", {"--reference", at("actor.keys.json"), at("fitted.json"), at("phonetic.json"), "--names",
                    "fitted,phonetic", "--audio", wav, "--transcript", text, "-o", at("comparison.json"),
                    "--plot", at("comparison.png")}, quiet);
  stage("render", {at("fitted.json"), "--audio", wav, "--view", "split", "--caption", kDemoDialogue, "-o",
                   at("dialogue.mp4")}, quiet);
}

}  // namespace phonoscope::app
