// The batch: rows to do made by worker processes, this program spawned again on one row
// each (its own GL context, failures of its own), `jobs` at a time.
#include "batch/batch.h"

#include "common/atomic_output.h"
#include "common/cleanup.h"
#include "common/subprocess.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace phonoscope::batch {
namespace {

// The worker's last line, without the "phonoscope: error: " it starts with.
std::string message(const std::string& line) {
  for (const char* prefix : {"phonoscope: error: ", "phonoscope: "})
    if (line.rfind(prefix, 0) == 0) return line.substr(std::strlen(prefix));
  return line;
}

// The worker process's arguments for one row: this command again, with --row.
std::vector<std::string> workerArguments(const BatchRequest& request, int row) {
  std::vector<std::string> a{"/proc/self/exe", "--quiet"};
  if (request.force) a.push_back("--force");
  char fps[32];
  std::snprintf(fps, sizeof fps, "%.17g", request.defaults.fps);
  a.insert(a.end(), {"batch", fs::absolute(request.manifest).string(), "--output=" + request.output.string(),
                     "--row=" + std::to_string(row), "--view=" + request.defaults.view,
                     "--size=" + request.defaults.size, std::string("--fps=") + fps});
  if (!request.defaults.mouth_crop.empty()) a.push_back("--mouth-crop=" + request.defaults.mouth_crop);
  if (!request.defaults.folder.empty()) a.push_back("--paths-from=" + fs::absolute(request.defaults.folder).string());
  for (const fs::path& folder : request.defaults.input_folders)
    a.push_back("--allow-inputs-under=" + fs::absolute(folder).string());
  return a;
}

std::string conflictMessage(const fs::path& folder, const ClipRequest& clip) {
  return metadataPath(folder, clip.id).string() + ": made from other options or not a batch's (use --force to redo)";
}

// The rows to do, the others counted in the tally (done, bad, conflicting).
std::vector<const ManifestRow*> rowsToDo(const BatchRequest& request, const std::vector<ManifestRow>& rows,
                                         BatchTally& tally) {
  std::vector<const ManifestRow*> todo;
  for (const ManifestRow& row : rows) {
    if (!inShard(row.number, request.shard)) continue;
    ++tally.selected;
    const RowState state = row.clip ? rowState(request.output, *row.clip) : RowState::ToDo;
    if (!row.clip)
      tally.failures[row.number] = rowLabel(row) + ": " + row.error;
    else if (state == RowState::Done && !request.force)
      ++tally.done;
    else if (state == RowState::Conflict && !request.force)
      tally.failures[row.number] = rowLabel(row) + ": " + conflictMessage(request.output, *row.clip);
    else
      todo.push_back(&row);
  }
  return todo;
}

void runWorkers(const BatchRequest& request, const std::vector<const ManifestRow*>& todo, BatchTally& tally) {
  auto report = [&] {
    if (request.progress) request.progress(tally.selected ? double(tally.finished()) / tally.selected : 1.0);
  };
  report();
  std::map<pid_t, std::pair<std::unique_ptr<common::ChildProcess>, const ManifestRow*>> running;
  std::size_t next = 0;
  while (next < todo.size() || !running.empty()) {
    while (int(running.size()) < request.jobs && next < todo.size()) {
      const ManifestRow* row = todo[next++];
      try {
        auto worker = std::make_unique<common::ChildProcess>(workerArguments(request, row->number));
        const pid_t pid = worker->pid();
        running.emplace(pid, std::make_pair(std::move(worker), row));
      } catch (const std::runtime_error& e) {
        tally.failures[row->number] = rowLabel(*row) + ": cannot start a worker process: " + e.what();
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
    common::ChildProcess& worker = *it->second.first;
    const ManifestRow& row = *it->second.second;
    const int exit = worker.reaped(status);
    if (WIFSIGNALED(status)) common::removeTemporariesOf(request.output, pid);  // it could not
    if (exit == 0)
      ++tally.made;
    else if (!worker.lastErrorLine().empty())
      tally.failures[row.number] = rowLabel(row) + ": " + message(worker.lastErrorLine());
    else
      tally.failures[row.number] = rowLabel(row) + ": " +
                                   (WIFSIGNALED(status) ? "worker killed by signal " + std::to_string(WTERMSIG(status))
                                                        : "worker failed with exit status " + std::to_string(exit));
    running.erase(it);
    report();
  }
}

// The request with its output folder made (after the manifest was read: a bad manifest
// makes nothing) and named absolutely, as the workers get it.
BatchRequest withOutputFolder(BatchRequest request) {
  std::error_code error;
  fs::create_directories(request.output, error);
  if (!fs::is_directory(request.output))
    throw std::runtime_error(request.output.string() + ": cannot make the output folder" +
                             (error ? " (" + error.message() + ")" : ""));
  request.output = fs::absolute(request.output).lexically_normal();
  return request;
}

}  // namespace

BatchTally runBatch(const BatchRequest& given) {
  const std::vector<ManifestRow> rows = readManifest(given.manifest, given.defaults);
  const BatchRequest request = withOutputFolder(given);
  common::registerChildFolder(request.output);  // a signal takes the workers' temporaries too
  BatchTally tally;
  runWorkers(request, rowsToDo(request, rows, tally), tally);
  return tally;
}

void runRow(const BatchRequest& given, int number) {
  const std::vector<ManifestRow> rows = readManifest(given.manifest, given.defaults);
  if (number < 1 || number > int(rows.size()))
    throw std::runtime_error("--row " + std::to_string(number) + ": " + given.manifest + " has " +
                             std::to_string(rows.size()) + " rows");
  const ManifestRow& row = rows[number - 1];
  if (!row.clip) throw std::runtime_error(given.manifest + ": " + rowLabel(row) + ": " + row.error);
  const BatchRequest request = withOutputFolder(given);  // a bad row makes nothing
  const RowState state = rowState(request.output, *row.clip);
  if (!request.force && state == RowState::Done) return;
  if (!request.force && state == RowState::Conflict) throw std::runtime_error(conflictMessage(request.output, *row.clip));
  clearRow(request.output, row.clip->id);
  makeClip(*row.clip, request.output);
}

}  // namespace phonoscope::batch
