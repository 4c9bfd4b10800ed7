#include "pipeline/demo.h"

#include "common/atomic_output.h"
#include "common/subprocess.h"
#include "compare/plot.h"
#include "compare/reference.h"
#include "compare/report.h"
#include "face/face_model.h"
#include "face/measurements.h"
#include "fitting/model_space.h"

#include <nlohmann/json.hpp>

#include <stdexcept>

namespace phonoscope::pipeline {

const char* const kDemoDialogue = "Bob, please move my blue map. Five wide boats wait by the pier.";

namespace {

namespace fs = std::filesystem;

struct NamedPose {
  std::string name;
  face::Pose pose;
};

// Fromkin's vowels (thesis Table 4) as tension sets of the default rig, found by searching
// the model for each vowel's mean width and height (tests/face checks such sets exist).
std::vector<NamedPose> vowelPoses() {
  return {{"vowel_a", {{"jaw", 0.297}, {"orbicularis_oris", 0.25}}},
          {"vowel_e", {{"jaw", 0.242}, {"orbicularis_oris", 0.287}, {"risorius_l", 0.02}, {"risorius_r", 0.02}}},
          {"vowel_i", {{"jaw", 0.214}, {"orbicularis_oris", 0.287}, {"risorius_l", 0.02}, {"risorius_r", 0.02}}},
          {"vowel_o", {{"jaw", 0.16}, {"orbicularis_oris", 0.722}}},
          {"vowel_u", {{"jaw", 0.106}, {"orbicularis_oris", 0.948}}}};
}

std::vector<NamedPose> demoPoses() {
  std::vector<NamedPose> all = vowelPoses();
  for (const auto& e : face::expressionNames()) all.push_back({"expression_" + e, face::expressionPose(e)});
  return all;
}

// Rest, then each pose held for a while, with ease-in-out between (thesis A.1).
speechmap::TrackSet demoTracks(const std::vector<NamedPose>& poses, int hold, int move) {
  speechmap::TrackSet tracks;
  int frame = 0;
  for (const auto& p : poses)
    for (const auto& [name, value] : p.pose) tracks[name];
  auto key = [&](const face::Pose& pose) {
    for (auto& [name, track] : tracks) {
      auto it = pose.find(name);
      double v = it == pose.end() ? 0.0 : it->second;
      track.add({frame, v, speechmap::Ease::EaseInOut});
      track.add({frame + hold, v, speechmap::Ease::EaseInOut});
    }
    frame += hold + move;
  };
  key({});
  for (const auto& p : poses) key(p.pose);
  key({});
  return tracks;
}

// Each pose as a mesh, a still and its measures; then the clip easing through them all.
void writePoses(const fs::path& dir, const PartProgress& progress) {
  const face::FaceModel model = face::defaultFace();
  const face::MouthModel mouth(model.rig);
  const std::vector<NamedPose> poses = demoPoses();
  nlohmann::json measures;
  const render::RenderOptions still;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const NamedPose& p = poses[k];
    const face::TriangleMesh mesh = face::poseMesh(model, p.pose);
    face::writeMesh(mesh, (dir / (p.name + ".obj")).string());
    render::renderStill(mesh, still, (dir / (p.name + ".png")).string(), p.name);
    const face::MouthMeasures m = face::measureMouth(mouth, p.pose);
    measures[p.name] = {{"tensions", p.pose}, {"width_mm", m.width_mm}, {"height_mm", m.height_mm},
                        {"area_mm2", m.area_mm2}, {"protrusion_mm", m.protrusion_mm}};
    if (progress) progress("stills", double(k + 1) / poses.size());
  }
  common::writeOutputFile((dir / "measures.json").string(), measures.dump(1) + "\n", false);
  const int hold = 10, move = 12;
  const speechmap::TrackSet tracks = demoTracks(poses, hold, move);
  render::ClipOptions clip;
  clip.render.view = render::View::Split;
  clip.fps = 25;
  clip.frame_count = static_cast<int>(poses.size() + 2) * (hold + move) - move + 1;
  clip.progress = [&](double f) {
    if (progress) progress("clip", f);
  };
  render::writeClip([&](int frame) { return face::poseMesh(model, speechmap::snapshot(tracks, frame)); }, clip,
                    (dir / "demo.mp4").string());
}

// espeak-ng (the program Debian's espeak-ng package installs) speaks `text` into a WAV file.
void speak(const std::string& text, const fs::path& wav) {
  const common::ProgramResult spoken =
      common::runProgram({"espeak-ng", "-v", "en-us", "-s", "150", "-w", wav.string(), text}, "Debian's espeak-ng");
  if (spoken.status != 0 || !fs::exists(wav)) throw std::runtime_error("espeak-ng: could not speak the demo dialogue");
}

// The actor's mouth on every frame of `tracks`, as keys in pixels of a 360 x 288 frontal
// camera (the GRID corpus frame), and the subset an animator would key: at the accents of
// the sound track and the opening extremes between them.
void writeActorKeys(const speechmap::FrameTracks& tracks, const audio::Audio& sound, const fs::path& all,
                    const fs::path& accents) {
  const face::Rig& rig = face::defaultRig();
  face::MouthModel model(rig);
  face::Camera camera;
  keys::KeySet keys;
  keys.fps = tracks.fps;
  keys.image_width = 360, keys.image_height = 288;
  keys.source = "phonoscope demo: coarticulated actor";
  std::vector<double> opening;
  for (int f = 0; f < tracks.frame_count; ++f) {
    face::MouthMeasures m = face::measureMouth(model, speechmap::snapshot(tracks, f));
    keys::MouthKey key = fitting::modelMouthKey(rig, m, camera);
    key.frame = f, key.time_s = f / tracks.fps;
    keys.keys.push_back(std::move(key));
    opening.push_back(m.height_mm);
  }
  common::writeOutputFile(all.string(), keys::keysJsonText(keys), false);
  std::vector<int> accent_frames;
  for (const audio::Accent& a : audio::analyse(sound, tracks.fps).accents)
    accent_frames.push_back(a.frame);
  keys::KeySet chosen = keys;
  chosen.keys.clear();
  for (int f : trace::keysAtAccents(accent_frames, opening)) chosen.keys.push_back(keys.keys[f]);
  common::writeOutputFile(accents.string(), keys::keysJsonText(chosen), false);
}

// Both syncs scored against the actor on every frame: the report and the plot.
void compareWithActor(const fs::path& dir, const audio::Audio& sound, const std::vector<speechmap::PhoneInterval>& phones,
                      const Sync& fitted, const Sync& phonetic) {
  const face::MouthModel model(face::defaultRig());
  const keys::KeySet actor = keys::readKeysFile((dir / "actor.keys.json").string());
  const compare::MouthSeries reference = compare::referenceSeries(actor, model, "actor.keys.json");
  const compare::Comparison comparison =
      compare::compareSyncs(reference, speechmap::bilabialFrames(phones, reference.fps),
                            {{"fitted", "fitted.json", fitted.tracks}, {"phonetic", "phonetic.json", phonetic.tracks}},
                            model);
  common::writeOutputFile((dir / "comparison.json").string(),
                          compare::reportJson(comparison, "actor.keys.json").dump(1) + "\n", false);
  std::vector<int> accents;
  for (const audio::Accent& a : audio::analyse(sound, reference.fps).accents) accents.push_back(a.frame);
  compare::writeOpeningPlot((dir / "comparison.png").string(), reference, comparison.series, {"fitted", "phonetic"},
                            accents);
  std::fputs(compare::scoreTable(comparison).c_str(), stdout);
}

void writeDialogue(const fs::path& dir, const PartProgress& progress, const Notes& notes) {
  auto at = [&](const char* name) { return (dir / name).string(); };
  speak(kDemoDialogue, at("dialogue.wav"));
  common::writeOutputFile(at("dialogue.txt"), std::string(kDemoDialogue) + "\n", false);
  const audio::Audio sound = audio::readSoundTrack(at("dialogue.wav"));
  SyncOptions actorOptions;
  actorOptions.notes = notes;
  speechmap::PhoneticOptions habits;  // the built-in defaults, then the actor's habits
  habits.coarticulation = true;
  habits.articulation = 0.85;
  habits.lead_frames = 0;
  actorOptions.phonetic = habits;
  const Sync actor = syncFromTranscript(sound, kDemoDialogue, actorOptions);
  writeActorKeys(actor.tracks, sound, at("actor.keys.json"), at("accents.keys.json"));
  SyncOptions options;
  options.notes = notes;
  const Sync fitted = syncFromKeys(sound, keys::readKeysFile(at("accents.keys.json")), options, "accents.keys.json");
  common::writeOutputFile(at("fitted.json"), speechmap::formatFrameTracks(fitted.tracks), false);
  const Sync phonetic = syncFromTranscript(sound, kDemoDialogue, options);
  common::writeOutputFile(at("phonetic.json"), speechmap::formatFrameTracks(phonetic.tracks), false);
  compareWithActor(dir, sound, phonetic.phones, fitted, phonetic);
  RenderRequest render;
  render.clip.render.view = render::View::Split;
  render.clip.audio = at("dialogue.wav");
  render.clip.caption = kDemoDialogue;
  render.clip.frame_count = soundFrames(sound, fitted.tracks.fps);
  render.clip.progress = [&](double f) {
    if (progress) progress("dialogue", f);
  };
  renderTracks(fitted.tracks, render, at("dialogue.mp4"));
}

}  // namespace

void writeDemo(const fs::path& folder, const PartProgress& progress, const Notes& notes) {
  writePoses(folder, progress);
  writeDialogue(folder, progress, notes);
}

}  // namespace phonoscope::pipeline
