// The phonoscope command line: one subcommand per job, each in its own cmd_*.cpp file.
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

namespace phonoscope::app {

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

// Runs a registered subcommand in this process with the given arguments (after its name),
// as if from the command line: the pipeline subcommands are their stages in order.
int runCommand(const std::string& name, const std::vector<std::string>& args);

// Options every subcommand shares.
struct CommonOptions {
  bool quiet = false;  // no progress output
  bool force = false;  // overwrite existing outputs
};
const CommonOptions& commonOptions();

}  // namespace phonoscope::app

#define PHONOSCOPE_CONCAT_(a, b) a##b
#define PHONOSCOPE_CONCAT(a, b) PHONOSCOPE_CONCAT_(a, b)
#define PHONOSCOPE_COMMAND(name, description, setup)                                \
  static const bool PHONOSCOPE_CONCAT(registered_, __LINE__) =                      \
      ::phonoscope::app::registerCommand({name, description, setup})
