// Progress of long jobs on standard error, so that logs and pipes stay clean: a bar, drawn
// only when standard error is a terminal and --quiet is off; or with --progress json one
// line {"stage":"sync","fraction":0.25} each time the job advances by a percent, for
// programs that run this one (as Rhubarb Lip Sync's --machineReadable).
#pragma once

#include <chrono>
#include <string>

namespace phonoscope::cli {

class Progress {
 public:
  explicit Progress(std::string label);  // the stage, as shown; JSON: its first step, 0
  ~Progress();                           // ends the line; JSON: the last step, 1 (unless failing)
  void update(double fraction);          // 0..1; a bar redraws at most ~20 times a second

 private:
  void line(double fraction);

  std::string label_;
  bool bar_, json_;
  int percent_ = -1;  // JSON: the last percent written
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace phonoscope::cli
