#include "common/atomic_output.h"

#include "common/cleanup.h"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;

namespace phonoscope::common {
namespace {

// Whether anything, a dangling link included, is at `p`.
bool present(const fs::path& p) {
  std::error_code error;
  return fs::exists(fs::symlink_status(p, error));
}

bool isFolder(const fs::path& p) {
  std::error_code error;
  return fs::is_directory(p, error);
}

bool isEmptyFolder(const fs::path& p) {
  std::error_code error;
  return fs::is_empty(p, error) && !error;
}

std::string prefixOf(const fs::path& target) { return "." + target.filename().stem().string() + ".tmp"; }

// The process id in a temporary's name ".NAME.tmp<PID>.XXXXXX", or 0 when it is not one.
pid_t temporaryPid(const std::string& name, const std::string& prefix) {
  if (name.rfind(prefix, 0) != 0) return 0;
  std::size_t i = prefix.size(), digits = 0;
  pid_t pid = 0;
  for (; i < name.size() && name[i] >= '0' && name[i] <= '9' && digits < 9; ++i, ++digits)
    pid = pid * 10 + (name[i] - '0');
  return digits > 0 && i < name.size() && name[i] == '.' ? pid : 0;
}

// Removes the temporaries in `folder` of outputs named like `target` whose process is gone.
void removeStaleTemporaries(const fs::path& folder, const fs::path& target) {
  std::error_code error;
  const std::string prefix = prefixOf(target);
  for (const fs::directory_entry& entry : fs::directory_iterator(folder.empty() ? "." : folder, error)) {
    const pid_t pid = temporaryPid(entry.path().filename().string(), prefix);
    if (pid > 0 && pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH) fs::remove_all(entry.path(), error);
  }
}

// A private folder in `folder` named as a temporary of `target`, made with mkdtemp (mode 0700).
fs::path makePrivateFolder(const fs::path& folder, const fs::path& target) {
  std::string pattern = (folder / (prefixOf(target) + std::to_string(::getpid()) + ".XXXXXX")).string();
  if (!::mkdtemp(pattern.data()))
    throw std::runtime_error(target.filename().string() + ": cannot create a temporary in " +
                             (folder.empty() ? std::string(".") : folder.string()));
  return pattern;
}

std::set<std::string> manifestNames(const fs::path& folder) {
  std::set<std::string> names;
  std::ifstream in(folder / kOutputManifest);
  // Plain names only: a manifest never reaches outside its folder.
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line != "." && line != ".." && line.find('/') == std::string::npos) names.insert(line);
  return names;
}

// The temporaries' shown names, in descending order: a path comes before any path it starts
// with, so a file inside a registered folder is replaced before the folder is.
struct ShownNames {
  std::mutex mutex;
  std::map<std::string, std::string, std::greater<>> names;
};

ShownNames& shownNames() {
  static ShownNames* n = new ShownNames;  // never destroyed: messages may be made at exit
  return *n;
}

// Moves `from` to `to`, failing with a message that names `shown`, not the temporary.
void moveInto(const fs::path& from, const fs::path& to, const std::string& shown) {
  std::error_code error;
  fs::rename(from, to, error);
  if (error) throw std::runtime_error(shown + ": cannot move into place (" + error.message() + ")");
}

void writeManifest(const fs::path& file, const std::vector<std::string>& names) {
  std::ofstream out(file, std::ios::binary);
  for (const std::string& n : names) out << n << "\n";
  if (!out.flush()) throw std::runtime_error(file.string() + ": cannot write");
}

}  // namespace

AtomicOutput::AtomicOutput(fs::path target, bool force) {
  std::string text = target.string();
  directory_ = !text.empty() && text.back() == '/';
  while (text.size() > 1 && text.back() == '/') text.pop_back();
  if (text.empty()) throw std::runtime_error("empty output path");
  target_ = text;
  const fs::path named = fs::absolute(target_).lexically_normal();
  const fs::path whole = named.has_filename() ? named : named.parent_path();
  if (!whole.has_filename()) throw std::runtime_error(text + ": not a file or folder name to write");
  name_ = whole.filename();

  if (directory_ && isFolder(target_)) {
    // Written inside the folder and moved in beside what is there.
    removeStaleTemporaries(target_, whole);
    if (!force && !isEmptyFolder(target_))
      throw std::runtime_error(text + ": output folder exists and is not empty (use --force to replace "
                                      "what Phonoscope wrote there)");
    private_ = makePrivateFolder(target_, whole);
    registerTemporary(private_);
    temporary_ = private_;
    showTemporaryAs(private_, text);
    merge_ = true;
    return;
  }
  // What --force cannot change first.
  if (present(target_) && (directory_ || isFolder(target_)))
    throw std::runtime_error(text + (directory_ ? ": exists and is not a folder" : ": is a folder, not a file"));
  if (present(target_) && !force) throw std::runtime_error(text + ": output exists (use --force to overwrite)");
  const fs::path folder = target_.parent_path();
  if (!folder.empty() && !isFolder(folder))
    throw std::runtime_error(text + ": folder " + folder.string() + " does not exist");
  removeStaleTemporaries(folder, whole);
  private_ = makePrivateFolder(folder, whole);
  registerTemporary(private_);
  temporary_ = directory_ ? private_ : private_ / whole.filename();
  showTemporaryAs(private_, directory_ ? text : (folder.empty() ? std::string(".") : folder.string()));
  if (!directory_) showTemporaryAs(temporary_, text);
}

AtomicOutput::~AtomicOutput() {
  unregisterTemporary(private_);
  if (committed_) return;
  std::error_code ignored;
  fs::remove_all(private_, ignored);
}

void AtomicOutput::write(const std::string& bytes) {
  std::ofstream f(temporary_, std::ios::binary);
  f.write(bytes.data(), std::streamsize(bytes.size()));
  if (!f.flush()) throw std::runtime_error(target_.string() + ": cannot write");
}

void AtomicOutput::commit() {
  if (directory_) {
    commitFolder();
  } else {
    moveInto(temporary_, target_, target_.string());  // replaces a file or a link, never what it points to
    fs::remove(private_);
  }
  committed_ = true;
}

// Moves the private folder's entries into the target folder (or the private folder into
// place when the target is new), replacing only what the target's manifest lists.
void AtomicOutput::commitFolder() {
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(private_))
    if (entry.path().filename() != kOutputManifest) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  if (!merge_) {  // a new folder
    writeManifest(private_ / kOutputManifest, names);
    moveInto(private_, target_, target_.string());
    return;
  }
  const std::set<std::string> ours = manifestNames(target_);
  for (const std::string& n : names)
    if (present(target_ / n) && !ours.count(n))
      throw std::runtime_error((target_ / n).string() +
                               ": not written by Phonoscope, so not replaced (nothing was changed)");
  writeManifest(private_ / kOutputManifest, names);
  // What Phonoscope wrote before goes to a folder of its own first, and is put back if a
  // move fails; then the new entries move in.
  const fs::path old = makePrivateFolder(target_, name_);
  showTemporaryAs(old, target_.string());
  std::vector<std::string> moved;
  try {
    for (const std::string& n : ours)
      if (present(target_ / n)) fs::rename(target_ / n, old / n), moved.push_back(n);
    if (present(target_ / kOutputManifest)) fs::rename(target_ / kOutputManifest, old / kOutputManifest);
    for (const std::string& n : names) fs::rename(private_ / n, target_ / n);
    fs::rename(private_ / kOutputManifest, target_ / kOutputManifest);
  } catch (...) {
    std::error_code ignored;
    for (const std::string& n : moved)
      if (!present(target_ / n)) fs::rename(old / n, target_ / n, ignored);
    if (!present(target_ / kOutputManifest)) fs::rename(old / kOutputManifest, target_ / kOutputManifest, ignored);
    throw;
  }
  fs::remove_all(old);
  fs::remove(private_);
}

ScratchFolder::ScratchFolder(const fs::path& folder, const fs::path& name)
    : path_(makePrivateFolder(folder, name)) {
  registerTemporary(path_);
}

ScratchFolder::~ScratchFolder() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
  unregisterTemporary(path_);
}

void showTemporaryAs(const fs::path& path, const std::string& shown) {
  ShownNames& n = shownNames();
  std::lock_guard<std::mutex> lock(n.mutex);
  n.names[path.string()] = shown;
  n.names[fs::absolute(path).lexically_normal().string()] = shown;
}

std::string shownMessage(std::string message) {
  ShownNames& n = shownNames();
  std::lock_guard<std::mutex> lock(n.mutex);
  for (const auto& [path, shown] : n.names)
    for (std::size_t at = message.find(path); at != std::string::npos; at = message.find(path, at + shown.size()))
      message.replace(at, path.size(), shown);
  return message;
}

void removeTemporariesOf(const fs::path& folder, pid_t pid) {
  const std::string mark = ".tmp" + std::to_string(pid) + ".";
  const std::size_t random = 6;  // mkdtemp's XXXXXX
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, error)) {
    const std::string name = entry.path().filename().string();
    if (name[0] == '.' && name.size() > mark.size() + random &&
        name.compare(name.size() - random - mark.size(), mark.size(), mark) == 0)
      fs::remove_all(entry.path(), error);
  }
}

void writeOutputFile(const std::string& target, const std::string& bytes, bool force) {
  if (target == "-") {
    std::cout.write(bytes.data(), std::streamsize(bytes.size()));
    if (!std::cout.flush()) throw std::runtime_error("standard output: cannot write");
    return;
  }
  AtomicOutput out(target, force);
  out.write(bytes);
  out.commit();
}

}  // namespace phonoscope::common
