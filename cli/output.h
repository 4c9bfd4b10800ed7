// An output named on the command line: "-" is standard output, anything else a file
// written atomically (common/atomic_output.h), refused when it exists unless --force.
// Made before the work, so an existing output is refused before the work is done.
#pragma once

#include "common/atomic_output.h"

#include <memory>
#include <string>

namespace phonoscope::cli {

class Output {
 public:
  explicit Output(const std::string& target);
  bool toStandardOutput() const { return !file_; }
  // Where a writer that needs a path writes (not for standard output: a usage error).
  std::string path() const;
  void write(const std::string& bytes);  // standard output, or the file's temporary
  void commit();                         // the file into place (nothing for standard output)

 private:
  std::string target_;
  std::unique_ptr<common::AtomicOutput> file_;
};

}  // namespace phonoscope::cli
