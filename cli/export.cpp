// phonoscope export: tension tracks to the tools animators use (exporters/): the
// tensions as JSON, TSV or CSV; mouth cues for 2D rigs as Rhubarb Lip Sync TSV, JSON or
// XML and Moho switch data; weights for the blendshape sets rigs already have (ARKit's 52
// as Live Link Face CSV or JSON, the 15 Oculus visemes); the animated face for 3D tools
// as binary glTF.
#include "cli/command.h"
#include "cli/input.h"
#include "cli/inputs.h"
#include "cli/output.h"
#include "cli/progress.h"
#include "common/text.h"
#include "exporters/exporter.h"
#include "face/character.h"

#include <optional>
#include <sstream>

namespace phonoscope::cli {
namespace {

struct ExportArgs {
  std::string tracks, format, output;
  std::optional<double> fps;  // set: resample to this frame rate first
  std::string sound_file;
  exporters::ExportOptions options;
  std::string shape_names = "rhubarb", target_names = "parameters", character;
};

// The --format given, or the one -o's extension names.
const exporters::Exporter& chosenExporter(const ExportArgs& args) {
  if (!args.format.empty()) return exporters::findExporter(args.format);
  if (const exporters::Exporter* e = exporters::exporterForFile(args.output)) return *e;
  throw UsageError("-o " + args.output + ": give --format (no format's extension ends the name)");
}

void checkOptions(const ExportArgs& args, const std::string& format) {
  if (args.fps && !(*args.fps > 0 && *args.fps <= 1000)) throw UsageError("--fps must be in (0, 1000]");
  const int k = args.options.in_betweens;
  if (k < 1 || k > 8) throw UsageError("--in-betweens must be 1..8");
  if (k > 1 && format != "gltf") throw UsageError("--in-betweens applies to --format gltf only");
  if (args.options.extended_shapes.find_first_not_of("GHX") != std::string::npos)
    throw UsageError("--shapes '" + args.options.extended_shapes + "': give the extended shapes the rig has, of G, H, X");
  if (args.shape_names != "rhubarb" && format != "moho") throw UsageError("--shape-names applies to --format moho only");
  if (args.target_names != "parameters" && format != "gltf") throw UsageError("--names applies to --format gltf only");
  if (args.target_names == "arkit" && k > 1) throw UsageError("--in-betweens applies to --names parameters only");
  if (!args.character.empty() && format != "gltf") throw UsageError("--character applies to --format gltf only");
  requireUtf8Argument(args.sound_file, "--sound-file");
}

int run(ExportArgs args) {
  const exporters::Exporter& exporter = chosenExporter(args);
  checkOptions(args, exporter.name());
  args.output = outputTarget(args.output, defaultStem(args.tracks) + exporter.extension());
  Output output(args.output);
  args.tracks = inputPath(args.tracks);
  common::requireReadableFile(args.tracks, "tracks file");
  std::shared_ptr<const face::Character> character;
  if (!args.character.empty())
    character = std::make_shared<const face::Character>(face::readCharacter(inputPath(args.character)));

  speechmap::FrameTracks tracks = speechmap::readFrameTracks(args.tracks);
  try {
    if (args.fps && tracks.frame_count > 0) tracks = speechmap::resample(tracks, *args.fps);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(args.tracks + ": " + e.what());
  }
  exporters::ExportOptions options = args.options;
  options.source = args.tracks;
  options.sound_file = args.sound_file.empty() ? tracks.sound_file : args.sound_file;
  options.shape_names =
      args.shape_names == "preston-blair" ? exporters::ShapeNames::PrestonBlair : exporters::ShapeNames::Rhubarb;
  options.morph_targets =
      args.target_names == "arkit" ? exporters::MorphTargets::Arkit : exporters::MorphTargets::Parameters;
  options.character = character;
  Progress progress("export " + exporter.name());
  options.progress = [&progress](double f) { progress.update(f); };
  std::ostringstream bytes;
  exporter.write(tracks, options, bytes);
  output.write(bytes.str());
  output.commit();
  return 0;
}

Runner setup(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  std::vector<std::string> names;
  std::string help = "Output format:";
  for (const auto& exporter : exporters::exporters()) {
    names.push_back(exporter->name());
    help += "\n  " + exporter->name() + " (" + exporter->extension() + "): " + exporter->description();
  }
  app.add_option("tracks", args->tracks, "Per-frame tension tracks (JSON, from `phonoscope sync`; '-': standard input)")
      ->required();
  app.add_option("--format", args->format, help + "\n(default: the format whose extension ends -o)")
      ->check(CLI::IsMember(names));
  app.add_option("-o,--output", args->output, "Output file ('-': standard output; DIR/: DIR/TRACKS' name + extension)")
      ->required();
  app.add_option("--fps", args->fps,
                 "Resample to this frame rate first (e.g. the Moho document's); default: the tracks'");
  app.add_option("--sound-file", args->sound_file,
                 "Sound file named in Rhubarb JSON/XML metadata (default: the one the tracks were synced to)");
  app.add_option("--shapes", args->options.extended_shapes,
                 "Mouth cues: the extended shapes the rig has, of G, H, X (Rhubarb's --extendedShapes; \"\": A-F only)")
      ->capture_default_str();
  app.add_option("--shape-names", args->shape_names,
                 "Moho: rhubarb (A-H, X) or preston-blair (MBP etc E AI O U FV L rest, for Moho/Papagayo mouth sets)")
      ->check(CLI::IsMember({"rhubarb", "preston-blair"}))
      ->capture_default_str();
  app.add_option("--names", args->target_names,
                 "glTF morph targets: parameters (one per tension track) or arkit (ARKit's 52 blendshapes, the "
                 "weights solved per frame)")
      ->check(CLI::IsMember({"parameters", "arkit"}))
      ->capture_default_str();
  app.add_option("--in-betweens", args->options.in_betweens,
                 "glTF: K morph targets (in-betweens at tension 1/K, 2/K, .., 1) for each parameter "
                 "the face does not follow linearly (jaw, blink, brows); 1: one target per parameter")
      ->capture_default_str();
  app.add_option("--character", args->character, "glTF: the character of `phonoscope rig` to export (default: the built-in face)");
  return [args] { return run(*args); };
}

}  // namespace

PHONOSCOPE_COMMAND("export", "Export tension tracks to animation tools (tracks, Rhubarb, Moho, ARKit, visemes, glTF)",
                   setup);

}  // namespace phonoscope::cli
