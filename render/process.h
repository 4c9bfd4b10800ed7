// Running the ffmpeg and ffprobe programs: spawned directly (no shell, so file names need
// no quoting), their standard error kept in an anonymous file for error messages.
// Internal to the render library.
#pragma once

#include <cstdio>
#include <string>
#include <sys/types.h>
#include <vector>

namespace phonoscope::render {

struct ProgramResult {
  int status = -1;   // exit status; -1 when killed by a signal
  std::string out;   // standard output
  std::string err;   // standard error
};

// Runs `argv` (argv[0] looked up on PATH) to completion with standard input closed.
// Throws when the program cannot be started (e.g. not installed).
ProgramResult runProgram(const std::vector<std::string>& argv);

// A program reading our data on its standard input (ffmpeg reading raw frames).
class PipedProgram {
 public:
  explicit PipedProgram(const std::vector<std::string>& argv);  // throws when it cannot start
  ~PipedProgram();  // if not finished: closes the pipe, kills and reaps the program
  PipedProgram(const PipedProgram&) = delete;
  PipedProgram& operator=(const PipedProgram&) = delete;

  // Writes all of `data`; false when the program has stopped reading (exited).
  bool write(const void* data, std::size_t bytes);
  int finish();  // closes its input and waits; the exit status (-1: killed)
  std::string errorTail() const;  // last line of what it wrote to standard error

 private:
  pid_t pid_ = -1;
  int input_ = -1;
  std::FILE* err_ = nullptr;
};

}  // namespace phonoscope::render
