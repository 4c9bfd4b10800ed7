// Mouth cues in Rhubarb Lip Sync's TSV (SPEC 9): `start_seconds<TAB>shape` per cue, times
// to the centisecond as Rhubarb writes them, and always a last line at the end holding
// the rest shape (X, or A without X), as Rhubarb closes its TSV, so rigs that read Rhubarb
// output play Phonoscope's sync.
#include "exporters/detail/formats.h"
#include "exporters/mouth_shapes.h"

#include <cmath>
#include <cstdio>

namespace phonoscope::exporters::detail {
namespace {

std::string cueLine(double start_s, char shape) {
  char line[48];
  std::snprintf(line, sizeof line, "%.2f\t%c\n", std::round(start_s * 100) / 100, shape);
  return line;
}

class RhubarbTsvExporter : public Exporter {
 public:
  std::string name() const override { return "rhubarb-tsv"; }
  std::string extension() const override { return ".rhubarb.tsv"; }
  std::string description() const override { return "Rhubarb Lip Sync mouth cues (TSV, shapes A-H, X)"; }

 protected:
  void writeTracks(const speechmap::FrameTracks& tracks, const ExportOptions& options,
                   std::ostream& out) const override {
    const std::vector<MouthCue> cues = mouthCues(tracks, options);
    for (const MouthCue& cue : cues) out << cueLine(cue.start / tracks.fps, cue.shape);
    out << cueLine(tracks.duration_s(), restShape(options));
  }
};

}  // namespace

std::unique_ptr<Exporter> rhubarbTsvExporter() { return std::make_unique<RhubarbTsvExporter>(); }

}  // namespace phonoscope::exporters::detail
