// Tension tracks as JSON, one object per frame: {"fps":25,"frame_count":N,"duration_s":..,
// "method":..,"parameters":[..],"frames":[{"jaw":0.3,..},..]} (plus "visemes":[..] when the
// input has the hint). The renderer's tracks shape, so `phonoscope render` reads it back.
#include "app/exporter.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace phonoscope::app {
namespace {

class JsonExporter : public Exporter {
 public:
  std::string name() const override { return "json"; }
  std::string extension() const override { return ".json"; }
  std::string description() const override { return "tensions per frame as JSON objects"; }

  std::string write(const ExportInput& input) const override {
    nlohmann::ordered_json frames = nlohmann::ordered_json::array();
    for (int f = 0; f < input.frame_count; ++f) {
      nlohmann::ordered_json frame = nlohmann::ordered_json::object();
      for (const std::string& name : input.parameters)
        frame[name] = std::round(input.tracks.at(name)[f] * 1e6) / 1e6;
      frames.push_back(std::move(frame));
    }
    nlohmann::ordered_json doc = {{"fps", input.fps},
                                  {"frame_count", input.frame_count},
                                  {"duration_s", input.duration_s()},
                                  {"method", input.method},
                                  {"parameters", input.parameters},
                                  {"frames", std::move(frames)}};
    if (!input.visemes.empty()) doc["visemes"] = input.visemes;
    return doc.dump() + "\n";
  }
};

PHONOSCOPE_EXPORTER(JsonExporter);

}  // namespace
}  // namespace phonoscope::app
