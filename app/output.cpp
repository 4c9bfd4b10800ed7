#include "app/output.h"

#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace fs = std::filesystem;

namespace phonoscope::app {

AtomicOutput::AtomicOutput(fs::path target, bool force) {
  std::string text = target.string();
  directory_ = !text.empty() && text.back() == '/';
  while (text.size() > 1 && text.back() == '/') text.pop_back();
  target_ = text;
  if (text.empty()) throw std::runtime_error("empty output path");
  if (fs::exists(target_) && !force)
    throw std::runtime_error(target_.string() + ": output exists (use --force to overwrite)");
  fs::path folder = target_.parent_path();
  if (!folder.empty() && !fs::is_directory(folder))
    throw std::runtime_error(target_.string() + ": folder " + folder.string() + " does not exist");
  // Keep the extension: tools such as ffmpeg choose the container by it.
  fs::path name = target_.filename();
  temporary_ = target_.parent_path() /
               ("." + name.stem().string() + ".tmp" + std::to_string(::getpid()) +
                name.extension().string());
  if (directory_) fs::create_directories(temporary_);
}

AtomicOutput::~AtomicOutput() {
  if (committed_) return;
  std::error_code ignored;
  fs::remove_all(temporary_, ignored);
}

void AtomicOutput::commit() {
  if (fs::is_directory(target_) && directory_) fs::remove_all(target_);
  fs::rename(temporary_, target_);
  committed_ = true;
}

void writeTextOutput(const std::string& target, const std::string& text, bool force) {
  if (target == "-") {
    std::cout << text;
    return;
  }
  AtomicOutput out(target, force);
  {
    std::ofstream f(out.temporary(), std::ios::binary);
    f << text;
    if (!f.flush()) throw std::runtime_error(target + ": cannot write");
  }
  out.commit();
}

std::string textOrFile(const std::string& argument) {
  std::error_code error;
  if (!fs::is_regular_file(argument, error)) return argument;
  std::ifstream in(argument);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void requireReadableFile(const std::string& path, const std::string& what) {
  if (!fs::exists(path)) throw std::runtime_error(path + ": " + what + " not found");
  if (!fs::is_regular_file(path)) throw std::runtime_error(path + ": " + what + " is not a file");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": " + what + " cannot be read");
}

}  // namespace phonoscope::app
