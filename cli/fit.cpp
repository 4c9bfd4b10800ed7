// phonoscope fit: the muscle tensions of every traced mouth key (fitting/fit.h; thesis
// Investigation 4), as a fit file for `phonoscope sync --fit`.
#include "cli/command.h"
#include "cli/input.h"
#include "cli/output.h"
#include "common/text.h"
#include "face/rig.h"
#include "fitting/fit.h"
#include "image/image.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

namespace phonoscope::cli {
namespace {

namespace fit = phonoscope::fitting;

struct FitArgs {
  std::string keys, output, rig, image_size;
  double smooth = 0, opening_weight = fit::FitOptions{}.opening_weight;
  std::optional<int> neutral;
  std::optional<double> fps;
};

// KEYS.keys.json (or KEYS.csv, ...) -> KEYS.fit.json.
std::string defaultOutput(const std::string& keys) {
  if (keys == "-") return "stdin.fit.json";
  std::string name = std::filesystem::path(keys).filename().string();
  const std::string suffix = ".keys.json";
  if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
    name.erase(name.size() - suffix.size());
  else
    name = std::filesystem::path(name).stem().string();
  return name + ".fit.json";
}

keys::CsvOptions csvOptions(const FitArgs& a) {
  keys::CsvOptions csv;
  if (a.fps) csv.fps = *a.fps;
  if (!a.image_size.empty()) {
    try {
      const common::Size size = common::parseSize(a.image_size, "--image-size", image::kMaxSide);
      csv.image_width = size.width;
      csv.image_height = size.height;
    } catch (const std::runtime_error& e) {
      throw UsageError(e.what());
    }
  }
  return csv;
}

std::string percent(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f %%", v);
  return text;
}

void reportSummary(const fit::FitResult& r) {
  const fit::FitSummary& s = r.summary;
  std::cerr << "fit: " << r.keys.size() << " keys, residual median " << percent(s.median_residual_pct)
            << ", worst " << percent(s.worst_residual_pct) << " (frame " << s.worst_frame << ") of the mouth width";
  if (r.neutral_frame) std::cerr << "; neutral key at frame " << *r.neutral_frame;
  std::cerr << "\n";
}

int runFit(FitArgs a) {
  if (!(a.smooth >= 0) || !std::isfinite(a.smooth)) throw UsageError("--smooth must be a weight >= 0");
  if (!(a.opening_weight >= 0) || !std::isfinite(a.opening_weight))
    throw UsageError("--opening-weight must be a weight >= 0");
  if (a.fps && !(*a.fps > 0 && *a.fps <= 1000)) throw UsageError("--fps must be in (0, 1000]");
  const keys::CsvOptions csv = csvOptions(a);
  Output out(outputTarget(a.output, defaultOutput(a.keys)));
  a.keys = inputPath(a.keys);
  if (!a.rig.empty()) a.rig = inputPath(a.rig);
  common::requireReadableFile(a.keys, "keys file");
  if (!a.rig.empty()) common::requireReadableFile(a.rig, "rig");

  const keys::KeySet keys = keys::readKeysFile(a.keys, csv);
  const face::MouthModel model(a.rig.empty() ? face::defaultRig() : face::readRig(a.rig));
  fit::FitOptions options;
  options.smooth_weight = a.smooth;
  options.opening_weight = a.opening_weight;
  options.space.neutral_frame = a.neutral;
  const fit::FitResult result = fit::fitKeys(keys, model, options, a.keys);

  out.write(fit::fitJsonText(result));
  out.commit();
  if (!commonOptions().quiet) reportSummary(result);
  if (result.summary.unconverged > 0) {
    std::string frames;
    for (const fit::KeyFit& k : result.keys)
      if (!k.converged) frames += (frames.empty() ? "" : ", ") + std::to_string(k.frame);
    std::cerr << "fit: warning: " << result.summary.unconverged << " key(s) did not converge (frames " << frames
              << "); they are in the output with \"converged\": false and the reason\n";
  }
  return 0;
}

Runner setup(CLI::App& app) {
  auto a = std::make_shared<FitArgs>();
  app.add_option("keys", a->keys, "Traced mouth keys (JSON keys file or CSV; '-': standard input)")->required();
  app.add_option("-o,--output", a->output,
                 "Fit file to write (default: KEYS.fit.json here; DIR/: in DIR; '-': standard output)");
  app.add_option("--rig", a->rig, "Rig JSON file (default: the built-in rig)");
  app.add_option("--opening-weight", a->opening_weight,
                 "How many times over the inner-lip opening's error counts (0: the points alone)")
      ->capture_default_str();
  app.add_option("--smooth", a->smooth,
                 "Temporal smoothing weight W toward the neighbouring keys (0: off; try 1-10)");
  app.add_option("--neutral", a->neutral,
                 "Frame of the neutral (closed, rest) key (default: the first closed key)");
  app.add_option("--fps", a->fps, "Frame rate of a CSV keys file that does not give one");
  app.add_option("--image-size", a->image_size, "Image size WxH of a CSV keys file in pixels that does not give one");
  return [a]() { return runFit(*a); };
}

}  // namespace

PHONOSCOPE_COMMAND("fit", "Muscle tensions for traced mouth keys (Ceres fit)", setup);

}  // namespace phonoscope::cli
