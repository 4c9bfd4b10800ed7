#include "cli/output.h"

#include "cli/command.h"

#include <iostream>

namespace phonoscope::cli {

Output::Output(const std::string& target) : target_(target) {
  if (target != "-") file_ = std::make_unique<common::AtomicOutput>(target, commonOptions().force);
}

std::string Output::path() const {
  if (!file_) throw UsageError("-o -: this output cannot go to standard output; name a file");
  return file_->temporary().string();
}

void Output::write(const std::string& bytes) {
  if (file_) return file_->write(bytes);
  std::cout.write(bytes.data(), std::streamsize(bytes.size()));
  if (!std::cout.flush()) throw std::runtime_error("standard output: cannot write");
}

void Output::commit() {
  if (file_) file_->commit();
}

}  // namespace phonoscope::cli
