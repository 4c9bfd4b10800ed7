// phonoscope demo: Phonoscope on its own sample. The face model: Fromkin's five vowels
// (SPEC 8) and the six expressions (thesis 4.6), each as a mesh and a rendered still with
// its measures, and a short clip easing from rest through every pose. The pipeline: a
// dialogue spoken by espeak-ng, synced from keys and from its transcript, compared and
// rendered with its sound (demo_dialogue.h).
#include "app/command.h"
#include "app/demo_dialogue.h"
#include "app/output.h"
#include "app/progress.h"
#include "face/face_model.h"
#include "face/measurements.h"
#include "render/render.h"
#include "speechmap/timeline.h"

#include <nlohmann/json.hpp>

#include <iostream>

namespace phonoscope::app {
namespace {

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

Runner setup(CLI::App& app) {
  auto out = std::make_shared<std::string>("demo-out/");
  app.add_option("-o,--output", *out, "Output folder (created; ends in /)");
  return [out]() {
    std::string folder = *out;
    if (folder.back() != '/') folder += '/';
    AtomicOutput output(folder, commonOptions().force);
    const std::filesystem::path dir = output.temporary();
    face::FaceModel model = face::defaultFace();
    face::MouthModel mouth(model.rig);
    std::vector<NamedPose> poses = demoPoses();
    nlohmann::json measures;
    render::RenderOptions still;
    {
      Progress progress("stills");
      for (size_t k = 0; k < poses.size(); ++k) {
        const NamedPose& p = poses[k];
        face::TriangleMesh mesh = face::poseMesh(model, p.pose);
        face::writeMesh(mesh, (dir / (p.name + ".obj")).string());
        render::renderStill(mesh, still, (dir / (p.name + ".png")).string(), p.name);
        face::MouthMeasures m = face::measureMouth(mouth, p.pose);
        measures[p.name] = {{"tensions", p.pose}, {"width_mm", m.width_mm}, {"height_mm", m.height_mm},
                            {"area_mm2", m.area_mm2}, {"protrusion_mm", m.protrusion_mm}};
        progress.update(double(k + 1) / poses.size());
      }
    }
    writeTextOutput((dir / "measures.json").string(), measures.dump(1) + "\n", false);
    const int hold = 10, move = 12;
    speechmap::TrackSet tracks = demoTracks(poses, hold, move);
    render::ClipOptions clip;
    clip.render.view = render::View::Split;
    clip.fps = 25;
    clip.frame_count = static_cast<int>(poses.size() + 2) * (hold + move) - move + 1;
    Progress progress("clip");
    clip.progress = [&](double f) { progress.update(f); };
    render::writeClip([&](int frame) { return face::poseMesh(model, speechmap::snapshot(tracks, frame)); },
                      clip, (dir / "demo.mp4").string());
    writeDialogueDemo(dir, commonOptions().quiet);
    output.commit();
    if (!commonOptions().quiet)
      std::cerr << "demo: wrote " << poses.size() << " poses, demo.mp4 and the dialogue's syncs, comparison and "
                << "dialogue.mp4 to " << folder << "\n";
    return 0;
  };
}

}  // namespace

PHONOSCOPE_COMMAND("demo", "The vowels and expressions of the default face, and the pipeline on a spoken dialogue",
                   setup);

}  // namespace phonoscope::app
