#include "program.h"

#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace fs = std::filesystem;

namespace phonoscope::test {
namespace {

// The environment with `extra` added, a NAME=... in it replacing the one of that name.
std::vector<std::string> environment(const std::vector<std::string>& extra) {
  std::vector<std::string> out;
  for (char** e = environ; *e; ++e) {
    const std::string entry = *e;
    bool replaced = false;
    for (const std::string& x : extra)
      replaced = replaced || entry.compare(0, x.find('=') + 1, x, 0, x.find('=') + 1) == 0;
    if (!replaced) out.push_back(entry);
  }
  out.insert(out.end(), extra.begin(), extra.end());
  return out;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (std::string& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

}  // namespace

std::vector<std::string> Ran::errLines() const {
  std::vector<std::string> lines;
  std::istringstream in(err);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

pid_t startProgram(const Start& start, const fs::path& err) {
  std::vector<std::string> argv{PHONOSCOPE_CLI};
  argv.insert(argv.end(), start.args.begin(), start.args.end());
  std::vector<std::string> env = environment(start.env);
  std::vector<char*> args = pointers(argv), envp = pointers(env);
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  const int in = ::open("/dev/null", O_RDONLY), out = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (in < 0 || out < 0 || ::dup2(in, 0) < 0 || ::dup2(out, 2) < 0 || ::chdir(start.folder.c_str()) != 0) ::_exit(126);
  if (start.before_exec) start.before_exec();
  ::execve(args[0], args.data(), envp.data());
  ::_exit(127);
}

Ran waitProgram(pid_t pid, const fs::path& err) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return {};
  Ran ran;
  ran.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  ran.err = readFile(err);
  return ran;
}

Ran runProgram(const Start& start) {
  const fs::path err = fs::temp_directory_path() / ("phonoscope_cli_err_" + std::to_string(::getpid()));
  Ran ran = waitProgram(startProgram(start, err), err);
  fs::remove(err);
  return ran;
}

std::map<std::string, std::string> snapshot(const fs::path& folder) {
  std::map<std::string, std::string> all;
  for (auto it = fs::recursive_directory_iterator(folder); it != fs::recursive_directory_iterator(); ++it) {
    const std::string name = fs::relative(it->path(), folder).string();
    if (it->is_symlink())
      all[name] = "-> " + fs::read_symlink(it->path()).string();
    else if (it->is_directory())
      all[name] = "<folder>";
    else
      all[name] = readFile(it->path());
  }
  return all;
}

fs::path scratch(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("phonoscope_cli_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

void writeFile(const fs::path& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace phonoscope::test
