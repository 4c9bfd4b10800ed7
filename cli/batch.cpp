// phonoscope batch: clips by the hundred from a manifest (CSV or JSON lines), each with a
// metadata JSON for dataset builders (batch/): rows made in parallel worker processes,
// resumable, one bad row reported and skipped, and a deterministic shard of the manifest
// for job arrays (Slurm, GNU parallel) spread over machines.
#include "batch/batch.h"
#include "cli/command.h"
#include "cli/input.h"
#include "cli/progress.h"
#include "common/atomic_output.h"
#include "render/render.h"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <thread>

namespace phonoscope::cli {
namespace {

struct BatchArgs {
  std::string manifest, output, shard;
  std::vector<std::string> input_folders;  // --allow-inputs-under
  std::optional<int> jobs;  // none: one per core
  std::optional<int> row;   // none: every row of the shard; else just this one, in this process
  batch::ManifestOptions defaults;
};

batch::BatchRequest request(const BatchArgs& args) {
  if (args.jobs && (*args.jobs < 1 || *args.jobs > 1024)) throw UsageError("--jobs must be in 1..1024");
  if (args.row && *args.row < 1) throw UsageError("--row must be a row number (1 is the first row after the header)");
  if (args.row && !args.shard.empty()) throw UsageError("give --row or --shard, not both");
  if (!(args.defaults.fps > 0 && args.defaults.fps <= 1000)) throw UsageError("--fps must be in (0, 1000]");
  batch::BatchRequest r;
  try {
    if (!args.shard.empty()) r.shard = batch::parseShard(args.shard);
    render::parseSize(args.defaults.size, "--size");
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
  if (args.output == "-") throw UsageError("-o -: a batch writes a folder; name one");
  try {
    render::parseView(args.defaults.view);
  } catch (const std::runtime_error& e) {
    throw UsageError("--view: " + std::string(e.what()));
  }
  try {
    render::parseShading(args.defaults.shading);
  } catch (const std::runtime_error& e) {
    throw UsageError("--shading: " + std::string(e.what()));
  }
  try {
    if (!args.defaults.background.empty()) render::parseColour(args.defaults.background);
  } catch (const std::runtime_error& e) {
    throw UsageError("--background: " + std::string(e.what()));
  }
  r.manifest = inputPath(args.manifest);
  r.defaults = args.defaults;
  if (args.manifest == "-" && r.defaults.folder.empty()) r.defaults.folder = std::filesystem::current_path();
  r.defaults.input_folders.assign(args.input_folders.begin(), args.input_folders.end());
  r.jobs = args.jobs.value_or(int(std::max(1u, std::thread::hardware_concurrency())));
  r.force = commonOptions().force;
  r.output = args.output;
  return r;
}

int run(const BatchArgs& args) {
  batch::BatchRequest r = request(args);
  if (args.row) {
    batch::runRow(r, *args.row);
    return 0;
  }
  Progress progress("batch");
  r.progress = [&](double f) { progress.update(f); };
  const batch::BatchTally tally = batch::runBatch(r);
  for (const auto& [number, message] : tally.failures) std::cerr << "phonoscope: batch: " << args.manifest << ": " << common::shownMessage(message) << "\n";
  if (!tally.failures.empty() || !commonOptions().quiet)
    std::cerr << "phonoscope: batch: " << tally.made << " made, " << tally.done << " already done, "
              << tally.failures.size() << " failed, of " << tally.selected << " rows"
              << (r.shard.count > 1 ? " in shard " + args.shard : "") << "\n";
  return tally.failures.empty() ? 0 : 1;
}

Runner setup(CLI::App& app) {
  auto args = std::make_shared<BatchArgs>();
  app.add_option("manifest", args->manifest,
                 "Clips to make: CSV with a header, or JSON lines (columns id, audio, transcript, video, view, "
                 "size, fps, silent, caption, speed, mouth_crop, shading, background, identity, variation; paths "
                 "relative to the manifest; '-': standard input)")
      ->required();
  app.add_option("-o,--output", args->output, "Output folder: <id>.mp4 and <id>.json per row (made if missing)")
      ->required();
  app.add_option("-j,--jobs", args->jobs, "Clips made at once (default: one per core)");
  app.add_option("--shard", args->shard, "Make only slice I of N of the rows (I/N, 0 <= I < N): rows with (row-1) % N == I");
  app.add_option("--row", args->row, "Make only this row (1 = the first after the header), in this process");
  app.add_option("--view", args->defaults.view, "View for rows that give none")->capture_default_str();
  app.add_option("--size", args->defaults.size, "Size for rows that give none")->capture_default_str();
  app.add_option("--fps", args->defaults.fps, "Frame rate for rows that give none")->capture_default_str();
  app.add_option("--mouth-crop", args->defaults.mouth_crop,
                 "Also a mouth-centred clip <id>.mouth.mp4 of this WIDTHxHEIGHT (e.g. 96x96), for rows that give none");
  app.add_option("--shading", args->defaults.shading, "Shading (phong, gouraud) for rows that give none")
      ->capture_default_str();
  app.add_option("--background", args->defaults.background, "Background colour for rows that give none");
  app.add_option("--paths-from", args->defaults.folder,
                 "Folder the manifest's relative paths start from (default: the manifest's; for standard input, "
                 "the current folder)");
  app.add_option("--allow-inputs-under", args->input_folders,
                 "Rows may also name files in this folder (repeatable; by default only the manifest's folder)");
  return [args] { return run(*args); };
}

}  // namespace

PHONOSCOPE_COMMAND("batch", "Clips from a manifest of many rows, in parallel, resumable, sharded", setup);

}  // namespace phonoscope::cli
