#include "cli/progress.h"

#include "cli/command.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <unistd.h>

namespace phonoscope::cli {

Progress::Progress(std::string label)
    : label_(std::move(label)),
      bar_(!commonOptions().json_progress && !commonOptions().quiet && ::isatty(STDERR_FILENO)),
      json_(commonOptions().json_progress) {
  if (json_) line(0.0);  // the stage has begun
}

Progress::~Progress() {
  if (json_ && std::uncaught_exceptions() == 0) line(1.0);
  if (!bar_) return;
  update(1.0);
  std::fputc('\n', stderr);
}

void Progress::line(double fraction) {
  const int percent = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 100);
  if (percent <= percent_) return;
  percent_ = percent;
  const nlohmann::json step = {{"stage", label_}, {"fraction", percent / 100.0}};
  std::fprintf(stderr, "%s\n", step.dump().c_str());
  std::fflush(stderr);
}

void Progress::update(double fraction) {
  if (json_) return line(fraction);
  if (!bar_) return;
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
