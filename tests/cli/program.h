// The phonoscope program run as a user runs it, for the command-line suites: its exit
// status, what it wrote to standard error, the folder it ran in before and after.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <sys/types.h>
#include <vector>

namespace phonoscope::test {

struct Ran {
  int status = -1;     // exit status; 128 + N when signal N killed it
  std::string err;     // standard error
  std::vector<std::string> errLines() const;
};

struct Start {
  std::vector<std::string> args;      // after the program's name
  std::filesystem::path folder;       // where it runs
  std::vector<std::string> env;       // NAME=VALUE added to (or replacing in) the environment
  std::function<void()> before_exec;  // run in the child before it becomes the program
};

// Starts the program; its standard input is /dev/null, its standard error goes to `err`.
pid_t startProgram(const Start& start, const std::filesystem::path& err);
// The status of a started program once it has stopped.
Ran waitProgram(pid_t pid, const std::filesystem::path& err);
// Both: the program run to its end.
Ran runProgram(const Start& start);

// Everything under `folder` (links not followed): relative path -> contents ("<folder>",
// "-> target" for a link, the bytes of a file).
std::map<std::string, std::string> snapshot(const std::filesystem::path& folder);

// A fresh scratch folder of this test process.
std::filesystem::path scratch(const std::string& name);

void writeFile(const std::filesystem::path& path, const std::string& bytes);
std::string readFile(const std::filesystem::path& path);

}  // namespace phonoscope::test
