// Mouth cues in Rhubarb Lip Sync's JSON (SPEC 9): {"metadata":{"soundFile":..,"duration":..},
// "mouthCues":[{"start":..,"end":..,"value":"A"},..]}, times to the centisecond; the cues
// cover the whole duration without gaps.
#include "exporters/detail/formats.h"
#include "exporters/mouth_shapes.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace phonoscope::exporters::detail {
namespace {

double centiseconds(double t_s) { return std::round(t_s * 100) / 100; }

class RhubarbJsonExporter : public Exporter {
 public:
  std::string name() const override { return "rhubarb-json"; }
  std::string extension() const override { return ".rhubarb.json"; }
  std::string description() const override { return "Rhubarb Lip Sync mouth cues (JSON, shapes A-H, X)"; }

 protected:
  void writeTracks(const speechmap::FrameTracks& tracks, const ExportOptions& options,
                   std::ostream& out) const override {
    using nlohmann::ordered_json;
    ordered_json cues = ordered_json::array();
    for (const MouthCue& cue : mouthCues(tracks, options))
      cues.push_back({{"start", centiseconds(cue.start / tracks.fps)},
                      {"end", centiseconds(cue.end / tracks.fps)},
                      {"value", std::string(1, cue.shape)}});
    ordered_json doc = {
        {"metadata", {{"soundFile", options.sound_file}, {"duration", centiseconds(tracks.duration_s())}}},
        {"mouthCues", std::move(cues)}};
    out << doc.dump(2) << "\n";
  }
};

}  // namespace

std::unique_ptr<Exporter> rhubarbJsonExporter() { return std::make_unique<RhubarbJsonExporter>(); }

}  // namespace phonoscope::exporters::detail
