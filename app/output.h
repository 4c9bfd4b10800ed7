// Output files written safely: to a temporary name beside the target, renamed into place
// only when complete, so a failed or interrupted job never leaves a half-written file and
// never replaces an existing output unless --force was given.
#pragma once

#include <filesystem>
#include <string>

namespace phonoscope::app {

class AtomicOutput {
 public:
  // Refuses (throws) when `target` exists and `force` is false, or its folder is missing.
  // A target ending in '/' is a directory output: the temporary is a directory too.
  AtomicOutput(std::filesystem::path target, bool force);
  ~AtomicOutput();  // removes the temporary unless committed
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::filesystem::path& temporary() const { return temporary_; }
  const std::filesystem::path& target() const { return target_; }
  void commit();  // renames the temporary to the target

 private:
  std::filesystem::path target_, temporary_;
  bool directory_ = false, committed_ = false;
};

// Writes `text` to `target` atomically ("-" writes to standard output).
void writeTextOutput(const std::string& target, const std::string& text, bool force);

// An argument that names a text file (its contents), or is the text itself (--transcript).
std::string textOrFile(const std::string& argument);

// Throws a one-line error naming `path` when it is not a readable regular file.
void requireReadableFile(const std::string& path, const std::string& what);

}  // namespace phonoscope::app
