// A progress bar for long jobs: drawn on standard error only when it is a terminal and
// --quiet is off; silent otherwise, so logs and pipes stay clean.
#pragma once

#include <chrono>
#include <string>

namespace phonoscope::cli {

class Progress {
 public:
  explicit Progress(std::string label);  // shown when stderr is a tty and not --quiet
  ~Progress();                           // ends the line
  void update(double fraction);          // 0..1; redraws at most ~20 times a second
  bool shown() const { return shown_; }

 private:
  std::string label_;
  bool shown_;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace phonoscope::cli
