#include "cli/output.h"

#include "cli/command.h"

#include <filesystem>
#include <fstream>
#include <iostream>

namespace phonoscope::cli {

namespace fs = std::filesystem;

std::string outputTarget(const std::string& given, const std::string& default_name) {
  if (given.empty()) return default_name;
  if (given.back() == '/') return given + default_name;
  return given;
}

std::string defaultStem(const std::string& input) {
  return input == "-" ? "stdin" : fs::path(input).stem().string();
}

Output::Output(const std::string& target, const std::string& as) : name_(target == "-" ? as : target) {
  if (target != "-") file_ = std::make_unique<common::AtomicOutput>(target, commonOptions().force);
}

std::string Output::path() {
  if (file_) return file_->temporary().string();
  if (name_.empty()) throw UsageError("-o -: this output cannot go to standard output; name a file");
  if (!standard_) {
    standard_ = std::make_unique<common::ScratchFolder>(fs::temp_directory_path(), "stdout");
    common::showTemporaryAs(standard_->path(), "standard output");
    common::showTemporaryAs(standard_->path() / fs::path(name_).filename(), "standard output");
  }
  return (standard_->path() / fs::path(name_).filename()).string();
}

void Output::write(const std::string& bytes) {
  if (file_) return file_->write(bytes);
  std::cout.write(bytes.data(), std::streamsize(bytes.size()));
  if (!std::cout.flush()) throw std::runtime_error("standard output: cannot write");
}

void Output::commit() {
  if (file_) return file_->commit();
  if (!standard_) return;
  std::ifstream in(path(), std::ios::binary);
  if (!in) throw std::runtime_error("standard output: nothing was written");
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) std::cout.write(buffer, in.gcount());
  if (!std::cout.flush()) throw std::runtime_error("standard output: cannot write");
}

}  // namespace phonoscope::cli
