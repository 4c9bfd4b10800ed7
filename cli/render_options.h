// The rendering options the clip-making commands share (render, run; pose's still takes
// view and size): parsed and checked into the pipeline's render request; bad values are
// usage errors.
#pragma once

#include "pipeline/pipeline.h"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace phonoscope::cli {

struct ClipArgs {
  std::string view = "front", size = "640x480", shading = "phong", background, backend = "auto";
  bool silent = false, slow_sound = false;
  std::string caption, character;
  double speed = 1;
  int samples = 4, lip_samples = 8;
  std::string identity, variation;  // seeds as given; empty: 0
};

void addClipOptions(CLI::App& app, ClipArgs& args);

// View, size, shading, samples, background and backend, checked.
render::RenderOptions renderOptions(const ClipArgs& args);

// A seed option's value: a whole number in 0..face::kMaxSeed (empty: 0); anything else is
// a usage error naming `option`.
std::uint64_t seedOption(const std::string& option, const std::string& text);

// Everything but the frame rate, the frame count and the sound, checked; `output` decides
// the format (a folder ending in '/' for PNGs, else .mp4, .mov or .mkv).
pipeline::RenderRequest renderRequest(const ClipArgs& args, const std::string& output);

}  // namespace phonoscope::cli
