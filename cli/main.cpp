// phonoscope: the command line entry point. Builds the CLI11 app from the registered
// subcommands, runs the chosen one and maps failures to exit statuses (0 ok, 1 failed,
// 2 bad usage). Messages never name a temporary file (common::shownMessage).
#include "cli/command.h"
#include "common/atomic_output.h"
#include "common/cleanup.h"

#include <algorithm>
#include <cstring>
#include <iostream>
#include <map>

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
  if (!gCommon.quiet) std::cerr << "phonoscope: " << stage << ": " << common::shownMessage(text) << "\n";
}

namespace {

// American spellings of subcommand names, as aliases.
const std::map<std::string, std::string> kAliases = {{"analyze", "analyse"}};

// Edits (insertions, deletions, substitutions, swaps of neighbours) from a to b.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] != b[j - 1])});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

// The first word that is neither an option of the program nor an option's value: what the
// user meant for the subcommand; empty when there is none.
std::string subcommandWord(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--progress") == 0) ++i;
    else if (argv[i][0] != '-') return argv[i];
  }
  return "";
}

// "'analize' is not a subcommand; did you mean 'analyse'?" when `word` is none.
std::string suggestion(const std::string& word) {
  if (word.empty() || kAliases.count(word)) return "";
  std::string closest;
  std::size_t best = std::string::npos;
  for (const Command& c : commands()) {
    if (c.name == word) return "";
    const std::size_t d = editDistance(word, c.name);
    if (d < best) best = d, closest = c.name;
  }
  std::string text = "'" + word + "' is not a subcommand";
  if (best <= std::max<std::size_t>(2, word.size() / 2)) text += "; did you mean '" + closest + "'?";
  return text + " (phonoscope --help lists them)";
}

}  // namespace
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
  std::string progress = "bar";
  cli.add_option("--progress", progress,
                 "bar: a progress bar on a terminal; json: one JSON line {\"stage\",\"fraction\"} per step on "
                 "standard error, for programs that run this one")
      ->check(CLI::IsMember({"bar", "json"}))
      ->capture_default_str();
  // Bad usage is one line, as every other failure is.
  cli.failure_message([](const CLI::App*, const CLI::Error& e) {
    return "phonoscope: " + std::string(e.what()) + " (see --help)\n";
  });

  auto& all = commands();
  std::sort(all.begin(), all.end(), [](auto& a, auto& b) { return a.name < b.name; });
  std::vector<std::pair<CLI::App*, Runner>> runners;
  for (const Command& c : all) {
    CLI::App* sub = cli.add_subcommand(c.name, c.description);
    for (const auto& [alias, name] : kAliases)
      if (name == c.name) sub->alias(alias);
    runners.emplace_back(sub, c.setup(*sub));
  }

  try {
    cli.parse(argc, argv);
    gCommon.json_progress = progress == "json";
  } catch (const CLI::ParseError& e) {
    const std::string unknown = suggestion(subcommandWord(argc, argv));
    if (!unknown.empty() && (dynamic_cast<const CLI::ExtrasError*>(&e) || dynamic_cast<const CLI::RequiredError*>(&e))) {
      std::cerr << "phonoscope: " << unknown << "\n";
      return 2;
    }
    int status = cli.exit(e);
    return status == 0 ? 0 : 2;
  }
  try {
    for (auto& [sub, run] : runners)
      if (sub->parsed()) return run();
  } catch (const UsageError& e) {
    std::cerr << "phonoscope: " << phonoscope::common::shownMessage(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "phonoscope: error: " << phonoscope::common::shownMessage(e.what()) << "\n";
    return 1;
  }
  return 2;
}
