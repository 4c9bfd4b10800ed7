// The phonoscope command line: one subcommand per job, each in a file of its own, a thin
// shell over the pipeline's stages (pipeline/) and the libraries: options in, a call, the
// outputs written.
//
// A subcommand registers itself with PHONOSCOPE_COMMAND(name, description, setup): setup
// adds the subcommand's options to its CLI11 App and returns the function that runs the
// job. Runners return an exit status: 0 ok, 1 failed. Bad usage (CLI11 parse errors,
// UsageError) exits 2; any other exception is reported as a failure, exit 1.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace phonoscope::cli {

using Runner = std::function<int()>;
using Setup = std::function<Runner(CLI::App&)>;

struct Command {
  std::string name;
  std::string description;
  Setup setup;
};

// Thrown for a bad option value found after parsing (exit status 2).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::vector<Command>& commands();
bool registerCommand(Command command);

// Options every subcommand shares.
struct CommonOptions {
  bool quiet = false;          // no progress bar, no notes
  bool force = false;          // overwrite existing outputs
  bool json_progress = false;  // progress as JSON lines on standard error (even with quiet)
};
const CommonOptions& commonOptions();

// A stage's note on standard error, "phonoscope: STAGE: text", unless --quiet.
void note(const std::string& stage, const std::string& text);

}  // namespace phonoscope::cli

#define PHONOSCOPE_CONCAT_(a, b) a##b
#define PHONOSCOPE_CONCAT(a, b) PHONOSCOPE_CONCAT_(a, b)
#define PHONOSCOPE_COMMAND(name, description, setup)                                \
  static const bool PHONOSCOPE_CONCAT(registered_, __LINE__) =                      \
      ::phonoscope::cli::registerCommand({name, description, setup})
