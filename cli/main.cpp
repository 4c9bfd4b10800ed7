// phonoscope: the command line entry point. Builds the CLI11 app from the registered
// subcommands, runs the chosen one and maps failures to exit statuses (0 ok, 1 failed,
// 2 bad usage).
#include "cli/command.h"
#include "common/cleanup.h"

#include <algorithm>
#include <iostream>

namespace phonoscope::cli {

std::vector<Command>& commands() {
  static std::vector<Command> all;
  return all;
}

bool registerCommand(Command command) {
  commands().push_back(std::move(command));
  return true;
}

static CommonOptions gCommon;
const CommonOptions& commonOptions() { return gCommon; }

void note(const std::string& stage, const std::string& text) {
  if (!gCommon.quiet) std::cerr << "phonoscope: " << stage << ": " << text << "\n";
}

}  // namespace phonoscope::cli

int main(int argc, char** argv) {
  using namespace phonoscope::cli;
  phonoscope::common::installSignalCleanup();
  CLI::App cli{"Phonoscope: muscle-driven 3D lip sync from a dialogue sound track"};
  cli.set_version_flag("--version", std::string("phonoscope ") + PHONOSCOPE_VERSION);
  cli.require_subcommand(1);
  cli.fallthrough();
  cli.add_flag("-q,--quiet", gCommon.quiet, "No progress output");
  cli.add_flag("-f,--force", gCommon.force, "Overwrite existing output files");
  // Bad usage is one line, as every other failure is.
  cli.failure_message([](const CLI::App*, const CLI::Error& e) {
    return "phonoscope: " + std::string(e.what()) + " (see --help)\n";
  });

  auto& all = commands();
  std::sort(all.begin(), all.end(), [](auto& a, auto& b) { return a.name < b.name; });
  std::vector<std::pair<CLI::App*, Runner>> runners;
  for (const Command& c : all) {
    CLI::App* sub = cli.add_subcommand(c.name, c.description);
    runners.emplace_back(sub, c.setup(*sub));
  }

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int status = cli.exit(e);
    return status == 0 ? 0 : 2;
  }
  try {
    for (auto& [sub, run] : runners)
      if (sub->parsed()) return run();
  } catch (const UsageError& e) {
    std::cerr << "phonoscope: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "phonoscope: error: " << e.what() << "\n";
    return 1;
  }
  return 2;
}
