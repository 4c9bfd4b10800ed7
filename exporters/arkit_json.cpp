// ARKit blendshape weights per frame as JSON, with the fit's error on every frame:
// {"format":"phonoscope-arkit","version":1,"fps","frame_count","duration_s","names":[52],
//  "fit":{"points":21,"rms_mm_median","rms_mm_max","worst_frame"},
//  "frames":[{"frame","time_s","weights":[52, names' order],"fit_rms_mm"}...]}.
#include "exporters/detail/formats.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace phonoscope::exporters::detail {
namespace {

double rounded(double value, double step) { return std::round(value / step) * step; }

double median(std::vector<double> x) {
  std::nth_element(x.begin(), x.begin() + std::ptrdiff_t(x.size() / 2), x.end());
  return x[x.size() / 2];
}

class ArkitJsonExporter : public Exporter {
 public:
  std::string name() const override { return "arkit-json"; }
  std::string extension() const override { return ".arkit.json"; }
  std::string description() const override {
    return "ARKit's 52 blendshape weights per frame as JSON, with the fit's error per frame";
  }

 protected:
  void writeTracks(const speechmap::FrameTracks& tracks, const ExportOptions& options,
                   std::ostream& out) const override {
    using nlohmann::ordered_json;
    const std::vector<ArkitFrame> frames = arkitFrames(tracks, options);
    ordered_json list = ordered_json::array();
    std::vector<double> errors;
    for (int f = 0; f < tracks.frame_count; ++f) {
      ordered_json weights = ordered_json::array();
      for (double w : frames[f].weights) weights.push_back(rounded(w, 1e-6));
      list.push_back({{"frame", f}, {"time_s", rounded(f / tracks.fps, 1e-6)}, {"weights", std::move(weights)},
                      {"fit_rms_mm", rounded(frames[f].fit_rms_mm, 1e-4)}});
      errors.push_back(frames[f].fit_rms_mm);
    }
    const auto worst = std::max_element(errors.begin(), errors.end());
    ordered_json doc = {{"format", "phonoscope-arkit"},
                        {"version", 1},
                        {"fps", tracks.fps},
                        {"frame_count", tracks.frame_count},
                        {"duration_s", tracks.duration_s()},
                        {"names", arkitNames()},
                        {"fit",
                         {{"points", ArkitSolver::mouthPointNames().size()},
                          {"rms_mm_median", rounded(median(errors), 1e-4)},
                          {"rms_mm_max", rounded(*worst, 1e-4)},
                          {"worst_frame", worst - errors.begin()}}},
                        {"frames", std::move(list)}};
    out << doc.dump() << "\n";
  }
};

}  // namespace

std::unique_ptr<Exporter> arkitJsonExporter() { return std::make_unique<ArkitJsonExporter>(); }

}  // namespace phonoscope::exporters::detail
