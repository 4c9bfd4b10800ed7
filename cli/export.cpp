// phonoscope export: tension tracks to the tools animators use (exporters/): the
// tensions as JSON, TSV or CSV; mouth cues for 2D rigs as Rhubarb Lip Sync TSV or JSON
// and Moho switch data; the animated face for 3D tools as binary glTF.
#include "cli/command.h"
#include "cli/inputs.h"
#include "cli/output.h"
#include "cli/progress.h"
#include "common/text.h"
#include "exporters/exporter.h"

#include <optional>
#include <sstream>

namespace phonoscope::cli {
namespace {

struct ExportArgs {
  std::string tracks, format, output;
  std::optional<double> fps;  // set: resample to this frame rate first
  std::string sound_file;
  int in_betweens = 1;
};

int run(const ExportArgs& args) {
  const exporters::Exporter& exporter = exporters::findExporter(args.format);
  if (args.fps && !(*args.fps > 0 && *args.fps <= 1000)) throw UsageError("--fps must be in (0, 1000]");
  if (args.in_betweens < 1 || args.in_betweens > 8) throw UsageError("--in-betweens must be 1..8");
  if (args.in_betweens > 1 && args.format != "gltf") throw UsageError("--in-betweens applies to --format gltf only");
  requireUtf8Argument(args.sound_file, "--sound-file");
  common::requireReadableFile(args.tracks, "tracks file");
  Output output(args.output);

  speechmap::FrameTracks tracks = speechmap::readFrameTracks(args.tracks);
  try {
    if (args.fps && tracks.frame_count > 0) tracks = speechmap::resample(tracks, *args.fps);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(args.tracks + ": " + e.what());
  }
  exporters::ExportOptions options;
  options.source = args.tracks;
  options.sound_file = args.sound_file;
  options.in_betweens = args.in_betweens;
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
  app.add_option("tracks", args->tracks, "Per-frame tension tracks (JSON, from `phonoscope sync`)")->required();
  app.add_option("--format", args->format, help)->required()->check(CLI::IsMember(names));
  app.add_option("-o,--output", args->output, "Output file ('-': standard output)")->required();
  app.add_option("--fps", args->fps,
                 "Resample to this frame rate first (e.g. the Moho document's); default: the tracks'");
  app.add_option("--sound-file", args->sound_file, "Sound file named in Rhubarb JSON metadata");
  app.add_option("--in-betweens", args->in_betweens,
                 "glTF: K morph targets (in-betweens at tension 1/K, 2/K, .., 1) for each parameter "
                 "the face does not follow linearly (jaw, blink, brows); 1: one target per parameter")
      ->capture_default_str();
  return [args] { return run(*args); };
}

}  // namespace

PHONOSCOPE_COMMAND("export", "Export tension tracks to animation tools (tracks, Rhubarb, Moho, glTF)", setup);

}  // namespace phonoscope::cli
