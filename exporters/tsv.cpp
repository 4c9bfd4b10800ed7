// Tension tracks as TSV: one row per frame, one column per parameter (spreadsheets,
// After Effects expressions, scripts).
#include "exporters/detail/formats.h"

namespace phonoscope::exporters::detail {
namespace {

class TsvExporter : public Exporter {
 public:
  std::string name() const override { return "tsv"; }
  std::string extension() const override { return ".tsv"; }
  std::string description() const override {
    return "tensions per frame, tab-separated (frame, time_s, one column per parameter)";
  }

 protected:
  void writeTracks(const speechmap::FrameTracks& tracks, const ExportOptions&, std::ostream& out) const override {
    writeTrackTable(tracks, '\t', out);
  }
};

}  // namespace

std::unique_ptr<Exporter> tsvExporter() { return std::make_unique<TsvExporter>(); }

}  // namespace phonoscope::exporters::detail
