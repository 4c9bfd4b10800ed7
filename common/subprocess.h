// Running other programs: ffmpeg and ffprobe (sound and video), espeak-ng (the demo's
// voice), and this program again (batch workers). A program is started directly with an
// argument vector (no shell: no text of the user's is ever parsed by one, file names need
// no quoting); it dies with the thread that started it (PR_SET_PDEATHSIG), so a killed
// Phonoscope leaves no orphans; what it writes to standard error is kept in an anonymous
// file for the error message.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>
#include <sys/types.h>
#include <vector>

namespace phonoscope::common {

struct ChildOptions {
  bool pipe_input = false;     // standard input is a pipe for write(); otherwise /dev/null
  bool pipe_output = false;    // standard output is a pipe for read(); otherwise...
  bool capture_output = false; // ... kept in an anonymous file for output(), or /dev/null
  std::string install_hint;    // added when the program is missing, e.g. "Debian's ffmpeg"
};

class ChildProcess {
 public:
  // argv[0] is looked up on PATH unless it holds a '/'. Throws "NAME: cannot run the
  // program (...)" when it cannot be started.
  explicit ChildProcess(const std::vector<std::string>& argv, const ChildOptions& options = {});
  ~ChildProcess();  // a child not yet reaped is killed (SIGKILL) and reaped
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  // Writes all of `data` to its standard input; false when it has stopped reading.
  bool write(const void* data, std::size_t bytes);
  void closeInput();
  // Reads up to `bytes` of its standard output; 0 at its end.
  std::size_t read(void* data, std::size_t bytes);
  // Closes its input, waits for it: its exit status, -1 when a signal killed it.
  int wait();
  // The same for a status waitpid() already took for it elsewhere.
  int reaped(int wait_status);
  std::string output() const;         // what it wrote (capture_output)
  std::string errors() const;         // what it wrote to standard error
  std::string lastErrorLine() const;  // its last non-blank line there

 private:
  pid_t pid_ = -1;
  int input_ = -1, output_ = -1;
  std::FILE* captured_ = nullptr;
  std::FILE* errors_ = nullptr;
};

struct ProgramResult {
  int status = -1;   // exit status; -1 when killed by a signal
  std::string out;   // standard output
  std::string err;   // standard error
};

// Runs `argv` to completion with standard input closed.
ProgramResult runProgram(const std::vector<std::string>& argv, const std::string& install_hint = "");

}  // namespace phonoscope::common
