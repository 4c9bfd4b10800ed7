// Output files written safely: into a private temporary folder beside the target (made
// with mkdtemp, so nothing planted there in advance is followed), renamed into place only
// when complete, so a failed or interrupted job never leaves a half-written file and never
// replaces an existing output unless --force was given.
//
// A folder output (a target ending in '/') is written whole into the temporary folder.
// Committed onto a new or empty folder, the temporary folder becomes it. Committed onto a
// folder that holds files (--force), only what Phonoscope wrote there before is replaced:
// the folder's manifest (.phonoscope-output, one name a line) lists it, other files stay,
// and a new file whose name is taken by a file Phonoscope did not write is refused before
// anything changes.
//
// Temporaries are named ".NAME.tmp<PID>.XXXXXX"; a signal that stops the process removes
// them (common/cleanup.h), and a later output to the same folder removes those whose
// process has gone (killed with SIGKILL, say). Messages never name a temporary: each is
// registered with the name it stands for (the target as the user named it) and
// shownMessage() puts that name in its place.
#pragma once

#include <filesystem>
#include <string>
#include <sys/types.h>

namespace phonoscope::common {

class AtomicOutput {
 public:
  // Refuses (throws) when `target` exists and `force` is false (an empty folder is not in
  // the way of a folder output), when its folder is missing, or when a file output would
  // replace a folder.
  AtomicOutput(std::filesystem::path target, bool force);
  ~AtomicOutput();  // removes the temporary unless committed
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  // Where to write: a file in the private folder for a file output (same name and
  // extension as the target: tools such as ffmpeg choose the container by it), the private
  // folder itself for a folder output.
  const std::filesystem::path& temporary() const { return temporary_; }
  const std::filesystem::path& target() const { return target_; }
  void write(const std::string& bytes);  // a file output's bytes, into temporary()
  void commit();  // moves the temporary into place

 private:
  void commitFolder();

  std::filesystem::path target_;     // as the user named it, without a trailing '/'
  std::filesystem::path name_;       // its name ("." and ".." resolved)
  std::filesystem::path private_;    // the mkdtemp folder
  std::filesystem::path temporary_;  // private_ / name, or private_ for a folder output
  bool directory_ = false;  // a folder output
  bool merge_ = false;      // into a folder that exists: private_ is inside it
  bool committed_ = false;
};

// A private folder (mkdtemp, mode 0700) named as a temporary of `name` in `folder`, removed
// with what it holds when destroyed or when a signal stops the process: where a writer
// that needs a path writes what goes to standard output, and where standard input is kept
// for readers that need a path.
class ScratchFolder {
 public:
  ScratchFolder(const std::filesystem::path& folder, const std::filesystem::path& name);
  ~ScratchFolder();
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Registers how messages name the temporary `path` (and what lies under it): `shown`.
// Registrations last as long as the process, so that a message made while a temporary is
// being removed (an exception leaving its scope) still names it rightly.
void showTemporaryAs(const std::filesystem::path& path, const std::string& shown);
// `message` with every registered temporary's path replaced by its shown name.
std::string shownMessage(std::string message);

// The manifest a folder output keeps of the names Phonoscope wrote into it.
inline constexpr const char* kOutputManifest = ".phonoscope-output";

// Removes the temporaries in `folder` of process `pid` (a child that was killed), whatever
// their output.
void removeTemporariesOf(const std::filesystem::path& folder, pid_t pid);

// Writes `bytes` to `target` atomically ("-" writes them to standard output).
void writeOutputFile(const std::string& target, const std::string& bytes, bool force);

}  // namespace phonoscope::common
