// phonoscope rig: makes any head speak (pipeline/rig.h): finds its landmarks on a front
// render (or reads them), places the muscle rig on them, binds its lips to the Bezier
// mouth and writes the character file the other commands take with --character.
#include "cli/command.h"
#include "cli/input.h"
#include "cli/output.h"
#include "face/character.h"
#include "pipeline/rig.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace phonoscope::cli {
namespace {

struct RigArgs {
  std::string head, output, landmarks, landmark_model = trace::kDefaultLandmarkModel;
  bool builtin = false;
};

// The mesh as the character file names it: relative to the file's folder.
std::string meshReference(const std::string& mesh, const std::string& output) {
  namespace fs = std::filesystem;
  const fs::path folder = output == "-" ? fs::current_path() : fs::absolute(output).parent_path();
  return fs::absolute(mesh).lexically_normal().lexically_relative(folder.lexically_normal()).string();
}

void summarise(const std::string& head, const face::Character& c) {
  const face::CharacterFit& f = c.fit;
  std::fprintf(stderr,
               "%s: %zu landmarks from %s (bent from the default face by %.1f mm on average, %.1f mm at most, at %s); "
               "%d lip vertices %.2f mm RMS from the Bezier lips (%.2f mm at most)%s\n",
               head.c_str(), f.landmarks.size(), f.landmarks_from.c_str(), f.mean_bend_mm, f.worst_bend_mm,
               f.worst.c_str(), f.lip_vertices, f.lip_rms_mm, f.lip_max_mm,
               c.added_cavity ? "; teeth and mouth cavity added" : "");
}

int run(const RigArgs& a) {
  if (a.builtin == !a.head.empty()) throw UsageError("give a HEAD mesh or --default");
  if (a.builtin && !a.landmarks.empty()) throw UsageError("--landmarks is for a HEAD mesh, not --default");
  if (isStandardStream(a.head)) throw UsageError("HEAD must be a file: the character file names it");
  Output output(outputTarget(a.output, a.builtin ? "default.character.json" : defaultStem(a.head) + ".character.json"));
  if (a.builtin) {
    output.write(face::characterToJson(face::defaultCharacter(), ""));
    output.commit();
    return 0;
  }
  const std::string landmarks = a.landmarks.empty() ? "" : inputPath(a.landmarks);
  const face::Character c = pipeline::rigHeadFile(a.head, landmarks, a.landmark_model);
  output.write(face::characterToJson(c, meshReference(a.head, output.name())));
  output.commit();
  summarise(a.head, c);
  return 0;
}

Runner setup(CLI::App& app) {
  auto a = std::make_shared<RigArgs>();
  app.add_option("head", a->head, "Head mesh to rig: .obj, .ply, .glb or .gltf, facing +z with +y up");
  app.add_option("-o,--output", a->output,
                 "Character file (JSON; default HEAD.character.json; DIR/: into DIR; '-': standard output)");
  app.add_option("--landmarks", a->landmarks,
                 "Landmarks of the head instead of finding them: {\"landmarks\":{NAME:[x,y,z]}} in the mesh's frame");
  app.add_flag("--default", a->builtin, "Write the built-in face's character (its rig, to edit) instead");
  app.add_option("--landmark-model", a->landmark_model, "dlib 68-point model used on the front render");
  return [a]() { return run(*a); };
}

}  // namespace

PHONOSCOPE_COMMAND("rig", "Rig any head mesh: find its landmarks, place the muscles, bind its lips", setup);

}  // namespace phonoscope::cli
