// Tension tracks as JSON, one object per frame: {"fps":25,"frame_count":N,"duration_s":..,
// "method":..,"parameters":[..],"frames":[{"jaw":0.3,..},..]} (plus "visemes":[..] when the
// tracks have the hint). The tracks file's per-frame shape, so `phonoscope render` reads it back.
#include "exporters/detail/formats.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace phonoscope::exporters::detail {
namespace {

class JsonExporter : public Exporter {
 public:
  std::string name() const override { return "json"; }
  std::string extension() const override { return ".json"; }
  std::string description() const override { return "tensions per frame as JSON objects"; }

 protected:
  void writeTracks(const speechmap::FrameTracks& tracks, const ExportOptions&, std::ostream& out) const override {
    const std::vector<std::string> parameters = speechmap::parameterOrder(tracks);
    nlohmann::ordered_json frames = nlohmann::ordered_json::array();
    for (int f = 0; f < tracks.frame_count; ++f) {
      nlohmann::ordered_json frame = nlohmann::ordered_json::object();
      for (const std::string& name : parameters) frame[name] = std::round(tracks.tracks.at(name)[f] * 1e6) / 1e6;
      frames.push_back(std::move(frame));
    }
    nlohmann::ordered_json doc = {{"fps", tracks.fps},
                                  {"frame_count", tracks.frame_count},
                                  {"duration_s", tracks.duration_s()},
                                  {"method", tracks.method},
                                  {"parameters", parameters},
                                  {"frames", std::move(frames)}};
    if (!tracks.visemes.empty()) doc["visemes"] = tracks.visemes;
    out << doc.dump() << "\n";
  }
};

}  // namespace

std::unique_ptr<Exporter> jsonExporter() { return std::make_unique<JsonExporter>(); }

}  // namespace phonoscope::exporters::detail
