// Moho switch data (.dat, SPEC 9): a first line `MohoSwitch1`, then `FRAME SHAPE` at each
// change of mouth shape, frames counted from 1 at the export's frame rate (choose it with
// --fps to match the Moho document), and a last switch to rest after the end, as Rhubarb
// writes it; shapes by letter or by Preston Blair's names (Moho's and Papagayo's sets).
#include "exporters/detail/formats.h"
#include "exporters/mouth_shapes.h"

namespace phonoscope::exporters::detail {
namespace {

class MohoExporter : public Exporter {
 public:
  std::string name() const override { return "moho"; }
  std::string extension() const override { return ".dat"; }
  std::string description() const override { return "Moho switch data (mouth shapes A-H, X per frame change)"; }

 protected:
  void writeTracks(const speechmap::FrameTracks& tracks, const ExportOptions& options,
                   std::ostream& out) const override {
    const std::vector<MouthCue> cues = mouthCues(tracks, options);
    out << "MohoSwitch1\n";
    for (const MouthCue& cue : cues) out << cue.start + 1 << " " << shapeName(cue.shape, options.shape_names) << "\n";
    out << tracks.frame_count + 1 << " " << shapeName(restShape(options), options.shape_names) << "\n";
  }
};

}  // namespace

std::unique_ptr<Exporter> mohoExporter() { return std::make_unique<MohoExporter>(); }

}  // namespace phonoscope::exporters::detail
