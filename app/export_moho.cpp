// Moho switch data (.dat, SPEC 9): a first line `MohoSwitch1`, then `FRAME SHAPE` at each
// change of mouth shape, frames counted from 1 at the export's frame rate (choose it with
// --fps to match the Moho document), the last switch to X (rest) as in Rhubarb's TSV.
#include "app/exporter.h"
#include "app/mouth_shapes.h"

namespace phonoscope::app {
namespace {

class MohoExporter : public Exporter {
 public:
  std::string name() const override { return "moho"; }
  std::string extension() const override { return ".dat"; }
  std::string description() const override { return "Moho switch data (mouth shapes A-H, X per frame change)"; }

  std::string write(const ExportInput& input) const override {
    std::vector<MouthCue> cues = mouthCues(input);
    std::string out = "MohoSwitch1\n";
    for (const MouthCue& cue : cues) out += std::to_string(cue.start + 1) + " " + cue.shape + "\n";
    if (cues.back().shape != 'X') out += std::to_string(input.frame_count + 1) + " X\n";
    return out;
  }
};

PHONOSCOPE_EXPORTER(MohoExporter);

}  // namespace
}  // namespace phonoscope::app
