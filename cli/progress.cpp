#include "cli/progress.h"

#include "cli/command.h"

#include <algorithm>
#include <cstdio>
#include <unistd.h>

namespace phonoscope::cli {

Progress::Progress(std::string label)
    : label_(std::move(label)), shown_(!commonOptions().quiet && ::isatty(STDERR_FILENO)) {}

Progress::~Progress() {
  if (!shown_) return;
  update(1.0);
  std::fputc('\n', stderr);
}

void Progress::update(double fraction) {
  if (!shown_) return;
  auto now = std::chrono::steady_clock::now();
  if (fraction < 1.0 && now - last_ < std::chrono::milliseconds(50)) return;
  last_ = now;
  fraction = std::clamp(fraction, 0.0, 1.0);
  constexpr int width = 30;
  int filled = static_cast<int>(fraction * width + 0.5);
  std::fprintf(stderr, "\r%-12s [%s%s] %3d%%", label_.c_str(), std::string(filled, '#').c_str(),
               std::string(width - filled, ' ').c_str(), static_cast<int>(fraction * 100 + 0.5));
  std::fflush(stderr);
}

}  // namespace phonoscope::cli
