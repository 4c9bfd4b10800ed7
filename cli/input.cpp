#include "cli/input.h"

#include "cli/command.h"
#include "common/atomic_output.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

namespace phonoscope::cli {
namespace {

constexpr const char* kStandardInput = "standard input";
constexpr const char* kTwice = "two inputs are '-': standard input can be read once";

// Standard input's copy, kept until the process ends.
std::unique_ptr<common::ScratchFolder>& copyFolder() {
  static std::unique_ptr<common::ScratchFolder> folder;
  return folder;
}

std::string copyStandardInput() {
  auto& folder = copyFolder();
  folder = std::make_unique<common::ScratchFolder>(std::filesystem::temp_directory_path(), "stdin");
  const std::filesystem::path copy = folder->path() / "stdin";
  common::showTemporaryAs(copy, kStandardInput);
  std::ofstream out(copy, std::ios::binary);
  char buffer[1 << 16];
  for (std::size_t got; (got = std::fread(buffer, 1, sizeof buffer, stdin)) > 0;) out.write(buffer, std::streamsize(got));
  if (std::ferror(stdin)) throw std::runtime_error(std::string(kStandardInput) + ": cannot read");
  if (!out.flush()) throw std::runtime_error(std::string(kStandardInput) + ": cannot keep a copy in " +
                                             std::filesystem::temp_directory_path().string());
  return copy.string();
}

}  // namespace

std::string inputPath(const std::string& argument) {
  if (!isStandardStream(argument)) return argument;
  if (copyFolder()) throw UsageError(kTwice);
  return copyStandardInput();
}

void requireOneStandardInput(const std::vector<std::string>& arguments) {
  if (std::count_if(arguments.begin(), arguments.end(), isStandardStream) > 1) throw UsageError(kTwice);
}

}  // namespace phonoscope::cli
