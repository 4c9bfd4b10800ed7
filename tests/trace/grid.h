// Shared by the tracing tests: the GRID clips (skipped when absent) and one landmark model
// for the whole test binary (loading it takes about a second).
#pragma once

#include "trace/trace.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>

namespace grid {

inline std::string folder() { return PHONOSCOPE_SHARED_DIR "/corpora/grid"; }
inline std::string clip(const std::string& name) { return folder() + "/" + name + ".mpg"; }
inline bool present() { return std::filesystem::exists(clip("bbaf2n")); }

inline const phonoscope::trace::LandmarkModel& model() {
  static const phonoscope::trace::LandmarkModel m;
  return m;
}

// Each clip traced once, with the default options.
inline const phonoscope::trace::Trace& trace(const std::string& name) {
  static std::map<std::string, std::unique_ptr<phonoscope::trace::Trace>> traces;
  auto& t = traces[name];
  if (!t) t = std::make_unique<phonoscope::trace::Trace>(phonoscope::trace::traceVideo(clip(name), model()));
  return *t;
}

}  // namespace grid

#define SKIP_WITHOUT_GRID()                                                              \
  if (!grid::present()) GTEST_SKIP() << "GRID clips not found in " << grid::folder()
