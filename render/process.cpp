#include "render/process.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace phonoscope::render {
namespace {

std::string readAll(std::FILE* f) {
  std::string text;
  if (!f) return text;
  std::rewind(f);
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) text.append(buffer, n);
  return text;
}

int waitFor(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Spawns argv with the given descriptors as its standard input, output and error.
pid_t spawn(const std::vector<std::string>& argv, int in, int out, int err, int closeInChild) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in, STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err, STDERR_FILENO);
  if (closeInChild >= 0) posix_spawn_file_actions_addclose(&actions, closeInChild);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  int code = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (code != 0)
    throw std::runtime_error(argv[0] + ": cannot run the program (" + std::strerror(code) +
                             (code == ENOENT ? "; install Debian's ffmpeg" : "") + ")");
  return pid;
}

std::string lastLine(const std::string& text) {
  std::size_t end = text.find_last_not_of("\r\n \t");
  if (end == std::string::npos) return "";
  std::size_t start = text.find_last_of("\r\n", end);
  return text.substr(start == std::string::npos ? 0 : start + 1, end + 1 - (start == std::string::npos ? 0 : start + 1));
}

}  // namespace

ProgramResult runProgram(const std::vector<std::string>& argv) {
  std::FILE* out = std::tmpfile();
  std::FILE* err = std::tmpfile();
  int devNull = open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (!out || !err || devNull < 0) {
    if (out) std::fclose(out);
    if (err) std::fclose(err);
    if (devNull >= 0) close(devNull);
    throw std::runtime_error("cannot create temporary files to run " + argv[0]);
  }
  ProgramResult result;
  try {
    pid_t pid = spawn(argv, devNull, fileno(out), fileno(err), -1);
    result.status = waitFor(pid);
  } catch (...) {
    std::fclose(out), std::fclose(err), close(devNull);
    throw;
  }
  result.out = readAll(out), result.err = readAll(err);
  std::fclose(out), std::fclose(err), close(devNull);
  return result;
}

PipedProgram::PipedProgram(const std::vector<std::string>& argv) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("cannot create a pipe to " + argv[0]);
  err_ = std::tmpfile();
  int devNull = open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (!err_ || devNull < 0) {
    close(fds[0]), close(fds[1]);
    if (devNull >= 0) close(devNull);
    throw std::runtime_error("cannot create a temporary file to run " + argv[0]);
  }
  try {
    pid_ = spawn(argv, fds[0], devNull, fileno(err_), fds[1]);
  } catch (...) {
    close(fds[0]), close(fds[1]), close(devNull);
    throw;
  }
  close(fds[0]), close(devNull);
  input_ = fds[1];
}

PipedProgram::~PipedProgram() {
  if (input_ >= 0) close(input_);
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    waitFor(pid_);
  }
  if (err_) std::fclose(err_);
}

bool PipedProgram::write(const void* data, std::size_t bytes) {
  // A program that exits early must give EPIPE here, not kill us with SIGPIPE: block
  // the signal on this thread and consume it if the write raised it.
  sigset_t pipeSignal, previous;
  sigemptyset(&pipeSignal);
  sigaddset(&pipeSignal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipeSignal, &previous);
  const char* p = static_cast<const char*>(data);
  bool ok = true;
  while (bytes > 0) {
    ssize_t n = ::write(input_, p, bytes);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ok = false;
      if (errno == EPIPE) {
        timespec zero{0, 0};
        sigtimedwait(&pipeSignal, nullptr, &zero);
      }
      break;
    }
    p += n, bytes -= std::size_t(n);
  }
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  return ok;
}

int PipedProgram::finish() {
  if (input_ >= 0) close(input_), input_ = -1;
  int status = waitFor(pid_);
  pid_ = -1;
  return status;
}

std::string PipedProgram::errorTail() const { return lastLine(readAll(err_)); }

}  // namespace phonoscope::render
