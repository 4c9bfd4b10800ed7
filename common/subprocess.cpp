#include "common/subprocess.h"

#include "common/cleanup.h"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <stdexcept>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace phonoscope::common {
namespace {

std::string readAll(std::FILE* f) {
  std::string text;
  if (!f) return text;
  std::rewind(f);
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) text.append(buffer, n);
  return text;
}

// The file that runs for `name`: itself when it holds a '/', else the first executable
// of that name on PATH (empty when there is none).
std::string executablePath(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  for (std::size_t start = 0; start <= dirs.size();) {
    std::size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    std::string candidate = (end > start ? dirs.substr(start, end - start) : ".") + "/" + name;
    struct stat s;
    if (::stat(candidate.c_str(), &s) == 0 && S_ISREG(s.st_mode) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
    start = end + 1;
  }
  return "";
}

std::FILE* anonymousFile() {
  std::FILE* f = std::tmpfile();
  if (!f) throw std::runtime_error(std::string("cannot create a temporary file: ") + std::strerror(errno));
  ::fcntl(::fileno(f), F_SETFD, FD_CLOEXEC);
  return f;
}

[[noreturn]] void cannotRun(const std::string& name, int code, const std::string& hint) {
  throw std::runtime_error(name + ": cannot run the program (" + std::strerror(code) +
                           (code == ENOENT && !hint.empty() ? "; install " + hint : "") + ")");
}

// In the child, between fork and exec: only async-signal-safe calls. Reports a failure
// to exec as errno on `report` (close-on-exec, so the parent reads nothing on success).
[[noreturn]] void becomeChild(const char* file, char* const* argv, const int fds[3], int report, pid_t parent) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(127);  // the parent died before the line above
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  for (int i = 0; i < 3; ++i)
    if (::dup2(fds[i], i) < 0) break;
  ::execv(file, argv);
  const int code = errno;
  ssize_t ignored = ::write(report, &code, sizeof code);
  (void)ignored;
  ::_exit(127);
}

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const ChildOptions& options) {
  const std::string file = executablePath(argv.at(0));
  if (file.empty()) cannotRun(argv[0], ENOENT, options.install_hint);
  int in[2] = {-1, -1}, out[2] = {-1, -1}, report[2] = {-1, -1};
  const int devNull = ::open("/dev/null", O_RDWR | O_CLOEXEC);
  errors_ = anonymousFile();
  if (options.capture_output) captured_ = anonymousFile();
  if (devNull < 0 || ::pipe2(report, O_CLOEXEC) != 0 || (options.pipe_input && ::pipe2(in, O_CLOEXEC) != 0) ||
      (options.pipe_output && ::pipe2(out, O_CLOEXEC) != 0))
    throw std::runtime_error(argv[0] + ": cannot make pipes to run it (" + std::strerror(errno) + ")");
  const int fds[3] = {options.pipe_input ? in[0] : devNull,
                      options.pipe_output ? out[1] : captured_ ? ::fileno(captured_) : devNull,
                      ::fileno(errors_)};
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ == 0) becomeChild(file.c_str(), args.data(), fds, report[1], parent);
  const int forkError = errno;
  for (int fd : {in[0], out[1], report[1], devNull})
    if (fd >= 0) ::close(fd);
  input_ = in[1], output_ = out[0];
  int code = pid_ < 0 ? forkError : 0;
  if (pid_ > 0 && ::read(report[0], &code, sizeof code) <= 0) code = 0;
  ::close(report[0]);
  if (code != 0) {
    if (pid_ > 0) ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
    cannotRun(argv[0], code, options.install_hint);
  }
  registerChild(pid_);
}

ChildProcess::~ChildProcess() {
  if (input_ >= 0) ::close(input_);
  if (output_ >= 0) ::close(output_);
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    while (::waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {
    }
    unregisterChild(pid_);
  }
  if (captured_) std::fclose(captured_);
  if (errors_) std::fclose(errors_);
}

bool ChildProcess::write(const void* data, std::size_t bytes) {
  // A program that exits early must give EPIPE here, not kill us with SIGPIPE: block the
  // signal on this thread and consume it if the write raised it.
  sigset_t pipeSignal, previous;
  sigemptyset(&pipeSignal);
  sigaddset(&pipeSignal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipeSignal, &previous);
  const char* p = static_cast<const char*>(data);
  bool ok = input_ >= 0;
  while (ok && bytes > 0) {
    const ssize_t n = ::write(input_, p, bytes);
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

void ChildProcess::closeInput() {
  if (input_ >= 0) ::close(input_), input_ = -1;
}

std::size_t ChildProcess::read(void* data, std::size_t bytes) {
  if (output_ < 0) return 0;
  for (;;) {
    const ssize_t n = ::read(output_, data, bytes);
    if (n < 0 && errno == EINTR) continue;
    return n > 0 ? std::size_t(n) : 0;
  }
}

int ChildProcess::wait() {
  closeInput();
  if (output_ >= 0) ::close(output_), output_ = -1;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0)
    if (errno != EINTR) {
      unregisterChild(pid_);
      pid_ = -1;
      return -1;
    }
  return reaped(status);
}

int ChildProcess::reaped(int wait_status) {
  unregisterChild(pid_);
  pid_ = -1;
  return WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1;
}

std::string ChildProcess::output() const { return readAll(captured_); }
std::string ChildProcess::errors() const { return readAll(errors_); }

std::string ChildProcess::lastErrorLine() const {
  const std::string text = errors();
  const std::size_t end = text.find_last_not_of("\r\n \t");
  if (end == std::string::npos) return "";
  const std::size_t start = text.find_last_of("\r\n", end);
  const std::size_t from = start == std::string::npos ? 0 : start + 1;
  return text.substr(from, end + 1 - from);
}

ProgramResult runProgram(const std::vector<std::string>& argv, const std::string& install_hint) {
  ChildOptions options;
  options.capture_output = true;
  options.install_hint = install_hint;
  ChildProcess child(argv, options);
  ProgramResult result;
  result.status = child.wait();
  result.out = child.output();
  result.err = child.errors();
  return result;
}

}  // namespace phonoscope::common
