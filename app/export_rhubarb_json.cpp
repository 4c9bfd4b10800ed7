// Mouth cues in Rhubarb Lip Sync's JSON (SPEC 9): {"metadata":{"soundFile":..,"duration":..},
// "mouthCues":[{"start":..,"end":..,"value":"A"},..]}, times to the centisecond; the cues
// cover the whole duration without gaps.
#include "app/exporter.h"
#include "app/mouth_shapes.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace phonoscope::app {
namespace {

double centiseconds(double t_s) { return std::round(t_s * 100) / 100; }

class RhubarbJsonExporter : public Exporter {
 public:
  std::string name() const override { return "rhubarb-json"; }
  std::string extension() const override { return ".json"; }
  std::string description() const override { return "Rhubarb Lip Sync mouth cues (JSON, shapes A-H, X)"; }

  std::string write(const ExportInput& input) const override {
    using nlohmann::ordered_json;
    ordered_json cues = ordered_json::array();
    for (const MouthCue& cue : mouthCues(input))
      cues.push_back({{"start", centiseconds(cue.start / input.fps)},
                      {"end", centiseconds(cue.end / input.fps)},
                      {"value", std::string(1, cue.shape)}});
    ordered_json doc = {
        {"metadata", {{"soundFile", input.sound_file}, {"duration", centiseconds(input.duration_s())}}},
        {"mouthCues", std::move(cues)}};
    return doc.dump(2) + "\n";
  }
};

PHONOSCOPE_EXPORTER(RhubarbJsonExporter);

}  // namespace
}  // namespace phonoscope::app
