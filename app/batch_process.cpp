// Worker processes of the batch: this program spawned again (posix_spawn of /proc/self/exe),
// each with its own GL context and failures of its own.
#include "app/batch.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace phonoscope::app::batch {
namespace {

std::string readAll(std::FILE* f) {
  std::string text;
  std::rewind(f);
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) text.append(buffer, n);
  return text;
}

// The last line the process wrote, without the "phonoscope: error: " it starts with.
std::string message(const std::string& err) {
  const std::size_t end = err.find_last_not_of("\r\n \t");
  if (end == std::string::npos) return "";
  const std::size_t start = err.find_last_of("\r\n", end);
  std::string line = err.substr(start == std::string::npos ? 0 : start + 1);
  line = line.substr(0, line.find_last_not_of("\r\n \t") + 1);
  for (const char* prefix : {"phonoscope: error: ", "phonoscope: "})
    if (line.rfind(prefix, 0) == 0) return line.substr(std::strlen(prefix));
  return line;
}

}  // namespace

SelfProcess::SelfProcess(const std::vector<std::string>& arguments) {
  err_ = std::tmpfile();
  const int devNull = open("/dev/null", O_RDWR | O_CLOEXEC);
  if (!err_ || devNull < 0) {
    if (err_) std::fclose(err_);
    if (devNull >= 0) close(devNull);
    throw std::runtime_error(std::string("cannot start a worker process: ") + std::strerror(errno));
  }
  fcntl(fileno(err_), F_SETFD, FD_CLOEXEC);  // other workers need not hold it
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, devNull, STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, devNull, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fileno(err_), STDERR_FILENO);
  std::vector<std::string> argv{"phonoscope"};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int code = posix_spawn(&pid_, "/proc/self/exe", &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(devNull);
  if (code != 0) {
    std::fclose(err_);
    pid_ = -1;
    throw std::runtime_error(std::string("cannot start a worker process: ") + std::strerror(code));
  }
}

SelfProcess::~SelfProcess() {
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    while (waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {
    }
  }
  std::fclose(err_);
}

std::string SelfProcess::reaped(int status) {
  pid_ = -1;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  std::string text = message(readAll(err_));
  if (!text.empty()) return text;
  if (WIFSIGNALED(status)) return "worker killed by signal " + std::to_string(WTERMSIG(status));
  return "worker failed with exit status " + std::to_string(WEXITSTATUS(status));
}

std::string SelfProcess::wait() {
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0)
    if (errno != EINTR) {
      pid_ = -1;
      return std::string("cannot wait for a worker process: ") + std::strerror(errno);
    }
  return reaped(status);
}

}  // namespace phonoscope::app::batch
