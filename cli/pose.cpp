// phonoscope pose: evaluates the face model for one pose: mouth measures as JSON, the
// posed mesh (OBJ/PLY), and the frontal 2D mouth points as a one-key traced-keys file
// (a synthetic key with known tensions, for testing the fit).
#include "cli/command.h"
#include "cli/input.h"
#include "cli/output.h"
#include "cli/render_options.h"
#include "common/text.h"
#include "face/character.h"
#include "face/face_model.h"
#include "face/identity.h"
#include "face/measurements.h"
#include "keys/keys.h"
#include "fitting/model_space.h"
#include "render/render.h"
#include "render/variation.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>

namespace phonoscope::cli {
namespace {

struct PoseArgs {
  std::vector<std::string> sets;
  std::string expression, rig, character, rig_out, output, keys_out, view = "front", size = "640x480";
  std::string identity, variation;  // seeds as given
  bool json = false;
  int lip_samples = 8;
  double pixels_per_mm = 4;
};

face::Pose parsePose(const PoseArgs& a) {
  face::Pose pose;
  if (!a.expression.empty()) {
    try {
      pose = face::expressionPose(a.expression);
    } catch (const std::runtime_error& e) {
      throw UsageError(std::string("--expression: ") + e.what());
    }
  }
  for (const std::string& s : a.sets) {
    auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UsageError("--set " + s + ": expected NAME=VALUE");
    std::string name = s.substr(0, eq), text = s.substr(eq + 1);
    try {
      pose[name] = common::parseNumber(text, "--set " + s);
    } catch (const std::runtime_error& e) {
      throw UsageError(e.what());
    }
  }
  return pose;
}

nlohmann::json measuresJson(const face::MouthMeasures& m) {
  nlohmann::json j = {{"width_mm", m.width_mm},       {"height_mm", m.height_mm},
                      {"outer_height_mm", m.outer_height_mm}, {"area_mm2", m.area_mm2},
                      {"protrusion_mm", m.protrusion_mm}};
  for (const auto& [name, p] : m.points) j["points"][name] = {p.x(), p.y(), p.z()};
  return j;
}

// The frontal projection of the mouth as a one-key keys file on a 360 x 288 image (the
// GRID corpus frame size).
keys::KeySet syntheticKey(const face::Rig& rig, const face::MouthMeasures& m, double ppm) {
  face::Camera camera;
  camera.pixels_per_mm = ppm;
  keys::KeySet set;
  set.fps = 25;
  set.image_width = 360;
  set.image_height = 288;
  set.source = "phonoscope pose";
  set.keys.push_back(fitting::modelMouthKey(rig, m, camera));
  return set;
}

// The face and the look of a pose: whose face, and the still's camera and light.
struct Look {
  face::Identity identity;
  render::Variation variation;
};

// The posed mesh (.obj, .ply) or a still (.png) into `out`; an OBJ's materials into `mtl`
// (none for an OBJ to standard output).
void writePose(const PoseArgs& a, const face::Character& model, const Look& look, const face::Pose& pose,
               Output& out, common::AtomicOutput* mtl) {
  const std::string ext = std::filesystem::path(out.name()).extension().string();
  render::RenderOptions still;
  if (ext == ".png") {
    ClipArgs view;
    view.view = a.view, view.size = a.size;
    still = renderOptions(view);
    still.palette = face::identityPalette(look.identity);
    render::applyVariation(look.variation, still);
  }
  face::PoseOptions options;
  options.lip_samples = a.lip_samples;
  if (ext == ".png") options.focus = render::gazeTarget(still);  // the eyes meet the camera
  face::TriangleMesh mesh = face::poseCharacter(model, pose, options);
  if (ext == ".png")
    render::renderStill(mesh, still, out.path());
  else
    face::writeMesh(mesh, out.path(), mtl != nullptr);
  if (mtl) std::filesystem::rename(std::filesystem::path(out.path()).replace_extension(".mtl"), mtl->temporary());
  out.commit();
  if (mtl) mtl->commit();
}

int run(PoseArgs a) {
  if (a.lip_samples < 2 || a.lip_samples > 64) throw UsageError("--lip-samples must be in 2..64");
  if (!(a.pixels_per_mm >= 0.01 && a.pixels_per_mm <= 1000)) throw UsageError("--pixels-per-mm must be in 0.01..1000");
  const std::string output = a.output.empty() ? "" : outputTarget(a.output, "pose.obj");
  const std::string keysOut = a.keys_out.empty() ? "" : outputTarget(a.keys_out, "pose.keys.json");
  const std::string rigOut = a.rig_out.empty() ? "" : outputTarget(a.rig_out, "rig.json");
  if (!output.empty() && output == keysOut) throw UsageError("-o and --keys-out name the same file");
  if (!rigOut.empty() && (rigOut == output || rigOut == keysOut)) throw UsageError("--rig-out names another output's file");
  if (a.json && (output == "-" || keysOut == "-" || rigOut == "-")) throw UsageError("--json and an output to standard output");
  const std::string ext = std::filesystem::path(output == "-" ? "pose.obj" : output).extension().string();
  if (!output.empty() && ext != ".obj" && ext != ".ply" && ext != ".png")
    throw UsageError("-o " + output + ": expected .obj, .ply or .png");
  face::Pose pose = parsePose(a);
  if (!a.rig.empty() && !a.character.empty()) throw UsageError("--rig and --character: give one");
  const Look look{face::identityFromSeed(seedOption("--identity", a.identity)),
                  render::variationFromSeed(seedOption("--variation", a.variation))};
  face::Character model = a.character.empty() ? face::defaultCharacter() : face::readCharacter(inputPath(a.character));
  if (model.builtin && look.identity.seed != 0) model.rig = (model.builtin = face::identityFace(look.identity))->rig;
  if (!a.rig.empty()) model.builtin->rig = model.rig = face::readRig(inputPath(a.rig));
  face::MouthModel mouth(model.rig);
  face::MouthMeasures measures;
  try {
    measures = face::measureMouth(mouth, pose);
  } catch (const std::runtime_error& e) {
    throw UsageError(std::string("--set: ") + e.what());
  }
  std::optional<Output> mesh, keysFile, rigFile;
  std::optional<common::AtomicOutput> mtl;  // an OBJ's MTL beside it, refused as the OBJ is when it exists
  if (!output.empty()) mesh.emplace(output, "pose.obj");
  if (!output.empty() && ext == ".obj" && output != "-")
    mtl.emplace(std::filesystem::path(output).replace_extension(".mtl"), commonOptions().force);
  if (!keysOut.empty()) keysFile.emplace(keysOut);
  if (!rigOut.empty()) rigFile.emplace(rigOut);
  if (mesh) writePose(a, model, look, pose, *mesh, mtl ? &*mtl : nullptr);
  if (keysFile) {
    const keys::KeySet key = syntheticKey(model.rig, measures, a.pixels_per_mm);
    const bool csv = std::filesystem::path(keysOut).extension() == ".csv";
    keysFile->write(csv ? keys::keysCsvText(key) : keys::keysJsonText(key));
    keysFile->commit();
  }
  if (rigFile) {
    rigFile->write(face::rigToJson(model.rig));
    rigFile->commit();
  }
  if (a.json || (output.empty() && keysOut.empty() && rigOut.empty())) std::cout << measuresJson(measures).dump(1) << "\n";
  return 0;
}

Runner setup(CLI::App& app) {
  auto a = std::make_shared<PoseArgs>();
  app.add_option("--set", a->sets, "Tension NAME=VALUE (0..1), repeatable")->type_name("NAME=VALUE");
  app.add_option("--expression", a->expression, "Start from an expression: happy, sad, angry, surprise, fear, disgust");
  auto* rig = app.add_option("--rig", a->rig, "Rig JSON file (default: the built-in rig)");
  app.add_option("--identity", a->identity, "Whose face: a seed 0..999999999999999999 (0: the default face)")
      ->excludes(rig);
  app.add_option("--variation", a->variation, "Light and camera of a .png still drawn from a seed (0: none)");
  app.add_option("--character", a->character, "Character file of `phonoscope rig`: pose that head");
  app.add_flag("--json", a->json, "Print the mouth measures and points as JSON");
  app.add_option("-o,--output", a->output,
                 "Write the posed mesh (.obj, .ply) or a rendered still (.png); '-': OBJ to standard output; "
                 "DIR/: DIR/pose.obj");
  app.add_option("--view", a->view, "View of a .png still: front, side, three-quarter, split, mouth");
  app.add_option("--size", a->size, "Size of a .png still, WxH");
  app.add_option("--keys-out", a->keys_out,
                 "Write the frontal 2D mouth points as a one-key keys file (.csv: CSV; '-': standard output)");
  app.add_option("--rig-out", a->rig_out, "Write the rig in use (JSON), to edit into another face's");
  app.add_option("--lip-samples", a->lip_samples, "Samples per lip patch side (2..64)");
  app.add_option("--pixels-per-mm", a->pixels_per_mm, "Scale of the --keys-out projection (0.01..1000)");
  return [a]() { return run(*a); };
}
}  // namespace

PHONOSCOPE_COMMAND("pose", "Evaluate the face model for one pose: measures, mesh, synthetic key", setup);

}  // namespace phonoscope::cli
