// Mouth cues in Rhubarb Lip Sync's XML: <rhubarbResult><metadata><soundFile>..</soundFile>
// <duration>..</duration></metadata><mouthCues><mouthCue start=".." end="..">A</mouthCue>..
// </mouthCues></rhubarbResult>, indented by two spaces, times to the centisecond, as
// Rhubarb writes it; the cues cover the whole duration without gaps.
#include "exporters/detail/formats.h"
#include "exporters/mouth_shapes.h"

#include <cmath>
#include <cstdio>

namespace phonoscope::exporters::detail {
namespace {

std::string centiseconds(double t_s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", std::round(t_s * 100) / 100);
  return text;
}

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

class RhubarbXmlExporter : public Exporter {
 public:
  std::string name() const override { return "rhubarb-xml"; }
  std::string extension() const override { return ".xml"; }
  std::string description() const override { return "Rhubarb Lip Sync mouth cues (XML, shapes A-H, X)"; }

 protected:
  void writeTracks(const speechmap::FrameTracks& tracks, const ExportOptions& options,
                   std::ostream& out) const override {
    out << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<rhubarbResult>\n  <metadata>\n"
        << "    <soundFile>" << escaped(options.sound_file) << "</soundFile>\n"
        << "    <duration>" << centiseconds(tracks.duration_s()) << "</duration>\n  </metadata>\n  <mouthCues>\n";
    for (const MouthCue& cue : mouthCues(tracks, options))
      out << "    <mouthCue start=\"" << centiseconds(cue.start / tracks.fps) << "\" end=\""
          << centiseconds(cue.end / tracks.fps) << "\">" << cue.shape << "</mouthCue>\n";
    out << "  </mouthCues>\n</rhubarbResult>\n";
  }
};

}  // namespace

std::unique_ptr<Exporter> rhubarbXmlExporter() { return std::make_unique<RhubarbXmlExporter>(); }

}  // namespace phonoscope::exporters::detail
