// An output named on the command line: "-" is standard output, anything else a file
// written atomically (common/atomic_output.h), refused when it exists unless --force.
// Made before the work, so an existing output is refused before the work is done.
//
// A writer that needs a path (a video, a PNG, a mesh) writes standard output's bytes into
// a private temporary file, sent to standard output on commit; the name `as` given for
// "-" tells it the format by its extension (e.g. "clip.mp4").
#pragma once

#include "common/atomic_output.h"

#include <memory>
#include <string>

namespace phonoscope::cli {

// The output a command's option names: `given`, or `default_name` when `given` is empty,
// or inside the folder `given` names with a trailing '/' (`-o out/`).
std::string outputTarget(const std::string& given, const std::string& default_name);

// NAME without its folder and extension, "stdin" for "-": the stem of default output names.
std::string defaultStem(const std::string& input);

class Output {
 public:
  explicit Output(const std::string& target, const std::string& as = "");
  bool toStandardOutput() const { return !file_; }
  // The name whose extension chooses the format: the target, or `as` for standard output.
  const std::string& name() const { return name_; }
  // Where a writer that needs a path writes: the file's temporary, or standard output's.
  std::string path();
  void write(const std::string& bytes);  // standard output, or the file's temporary
  void commit();  // the file into place, or the bytes written to path() to standard output

 private:
  std::string name_;
  std::unique_ptr<common::AtomicOutput> file_;
  std::unique_ptr<common::ScratchFolder> standard_;  // for path() to standard output
};

}  // namespace phonoscope::cli
