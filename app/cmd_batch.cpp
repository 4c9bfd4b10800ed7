// phonoscope batch: clips by the hundred from a manifest (CSV or JSON lines), each with a
// metadata JSON for dataset builders; rows made in parallel worker processes, resumable,
// one bad row reported and skipped, and a deterministic shard of the manifest for job
// arrays (Slurm, GNU parallel) spread over machines.
#include "app/batch.h"
#include "app/command.h"
#include "app/progress.h"
#include "render/render.h"

#include <cerrno>
#include <cstring>
#include <iostream>
#include <map>
#include <memory>
#include <sys/wait.h>
#include <thread>

namespace fs = std::filesystem;

namespace phonoscope::app {
namespace {

using namespace batch;

struct BatchArgs {
  std::string manifest, output, shard;
  int jobs = 0;  // 0: one per core
  int row = 0;   // 0: every row of the shard; else just this one, in this process
  ManifestOptions defaults;
};

void note(const std::string& text) { std::cerr << "phonoscope: batch: " << text << "\n"; }

std::string conflictMessage(const fs::path& folder, const ClipRequest& clip) {
  return metadataPath(folder, clip.id).string() + ": made from other options or not a batch's (use --force to redo)";
}

// The worker process's arguments for one row: this command again, with --row.
std::vector<std::string> workerArguments(const BatchArgs& args, const fs::path& folder, int row) {
  std::vector<std::string> a{"--quiet"};
  if (commonOptions().force) a.push_back("--force");
  a.insert(a.end(), {"batch", fs::absolute(args.manifest).string(), "--output=" + folder.string(),
                     "--row=" + std::to_string(row), "--view=" + args.defaults.view,
                     "--size=" + args.defaults.size, "--fps=" + std::to_string(args.defaults.fps)});
  return a;
}

int runRow(const BatchArgs& args, const std::vector<ManifestRow>& rows, const fs::path& folder) {
  if (args.row > int(rows.size()))
    throw UsageError("--row " + std::to_string(args.row) + ": " + args.manifest + " has " +
                     std::to_string(rows.size()) + " rows");
  const ManifestRow& row = rows[args.row - 1];
  if (!row.clip) throw std::runtime_error(args.manifest + ": " + rowLabel(row) + ": " + row.error);
  const RowState state = rowState(folder, *row.clip);
  if (!commonOptions().force && state == RowState::Done) {
    if (!commonOptions().quiet) note(rowLabel(row) + ": already done");
    return 0;
  }
  if (!commonOptions().force && state == RowState::Conflict)
    throw std::runtime_error(conflictMessage(folder, *row.clip));
  clearRow(folder, row.clip->id);
  makeClip(*row.clip, folder);
  return 0;
}

struct Tally {
  int selected = 0, done = 0, made = 0;
  std::map<int, std::string> failures;  // by row number
  int finished() const { return done + made + int(failures.size()); }
};

// Runs the rows to do, `jobs` worker processes at a time.
void runWorkers(const BatchArgs& args, const fs::path& folder, int jobs,
                const std::vector<const ManifestRow*>& todo, Tally& tally) {
  Progress progress("batch");
  progress.update(tally.selected ? double(tally.finished()) / tally.selected : 1.0);
  std::map<pid_t, std::pair<std::unique_ptr<SelfProcess>, const ManifestRow*>> running;
  std::size_t next = 0;
  while (next < todo.size() || !running.empty()) {
    while (int(running.size()) < jobs && next < todo.size()) {
      const ManifestRow* row = todo[next++];
      try {
        auto worker = std::make_unique<SelfProcess>(workerArguments(args, folder, row->number));
        const pid_t pid = worker->pid();
        running.emplace(pid, std::make_pair(std::move(worker), row));
      } catch (const std::runtime_error& e) {
        tally.failures[row->number] = rowLabel(*row) + ": " + e.what();
      }
    }
    if (running.empty()) continue;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("cannot wait for the workers: ") + std::strerror(errno));
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::string failure = it->second.first->reaped(status);
    if (failure.empty())
      ++tally.made;
    else
      tally.failures[it->second.second->number] = rowLabel(*it->second.second) + ": " + failure;
    running.erase(it);
    progress.update(double(tally.finished()) / tally.selected);
  }
}

int run(const BatchArgs& args) {
  if (args.jobs < 0 || args.jobs > 1024) throw UsageError("--jobs must be in 1..1024");
  if (args.row < 0) throw UsageError("--row must be a row number (1 is the first row after the header)");
  if (args.row && !args.shard.empty()) throw UsageError("give --row or --shard, not both");
  Shard shard;
  try {
    if (!args.shard.empty()) shard = parseShard(args.shard);
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
  if (!(args.defaults.fps > 0 && args.defaults.fps <= 1000)) throw UsageError("--fps must be in (0, 1000]");
  try {
    render::parseView(args.defaults.view);
    render::parseSize(args.defaults.size);
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
  BatchArgs checked = args;
  checked.defaults.video_rows = runCommandAvailable();
  const std::vector<ManifestRow> rows = readManifest(args.manifest, checked.defaults);
  std::error_code error;
  fs::create_directories(args.output, error);
  if (!fs::is_directory(args.output))
    throw std::runtime_error(args.output + ": cannot make the output folder" + (error ? " (" + error.message() + ")" : ""));
  const fs::path folder = fs::absolute(args.output).lexically_normal();
  if (args.row) return runRow(checked, rows, folder);

  Tally tally;
  std::vector<const ManifestRow*> todo;
  for (const ManifestRow& row : rows) {
    if (!inShard(row.number, shard)) continue;
    ++tally.selected;
    const RowState state = row.clip ? rowState(folder, *row.clip) : RowState::ToDo;
    if (!row.clip)
      tally.failures[row.number] = rowLabel(row) + ": " + row.error;
    else if (state == RowState::Done && !commonOptions().force)
      ++tally.done;
    else if (state == RowState::Conflict && !commonOptions().force)
      tally.failures[row.number] = rowLabel(row) + ": " + conflictMessage(folder, *row.clip);
    else
      todo.push_back(&row);
  }
  const int jobs = args.jobs ? args.jobs : int(std::max(1u, std::thread::hardware_concurrency()));
  runWorkers(checked, folder, jobs, todo, tally);

  for (const auto& [number, message] : tally.failures) note(args.manifest + ": " + message);
  if (!tally.failures.empty() || !commonOptions().quiet)
    note(std::to_string(tally.made) + " made, " + std::to_string(tally.done) + " already done, " +
         std::to_string(tally.failures.size()) + " failed, of " + std::to_string(tally.selected) + " rows" +
         (shard.count > 1 ? " in shard " + args.shard : ""));
  return tally.failures.empty() ? 0 : 1;
}

Runner setup(CLI::App& app) {
  auto args = std::make_shared<BatchArgs>();
  app.add_option("manifest", args->manifest,
                 "Clips to make: CSV with a header, or JSON lines (columns id, audio, transcript, video, view, "
                 "size, fps, silent, caption, speed; paths relative to the manifest)")
      ->required();
  app.add_option("-o,--output", args->output, "Output folder: <id>.mp4 and <id>.json per row (made if missing)")
      ->required();
  app.add_option("-j,--jobs", args->jobs, "Clips made at once (default: one per core)");
  app.add_option("--shard", args->shard, "Make only slice I of N of the rows (I/N, 0 <= I < N): rows with (row-1) % N == I");
  app.add_option("--row", args->row, "Make only this row (1 = the first after the header), in this process");
  app.add_option("--view", args->defaults.view, "View for rows that give none")->capture_default_str();
  app.add_option("--size", args->defaults.size, "Size for rows that give none")->capture_default_str();
  app.add_option("--fps", args->defaults.fps, "Frame rate for rows that give none")->capture_default_str();
  return [args] { return run(*args); };
}

}  // namespace

PHONOSCOPE_COMMAND("batch", "Clips from a manifest of many rows, in parallel, resumable, sharded", setup);

}  // namespace phonoscope::app
