// Tension tracks as CSV (RFC 4180): one row per frame, one column per parameter.
#include "exporters/detail/formats.h"

namespace phonoscope::exporters::detail {
namespace {

class CsvExporter : public Exporter {
 public:
  std::string name() const override { return "csv"; }
  std::string extension() const override { return ".csv"; }
  std::string description() const override {
    return "tensions per frame, comma-separated (frame, time_s, one column per parameter)";
  }

 protected:
  void writeTracks(const speechmap::FrameTracks& tracks, const ExportOptions&, std::ostream& out) const override {
    writeTrackTable(tracks, ',', out);
  }
};

}  // namespace

std::unique_ptr<Exporter> csvExporter() { return std::make_unique<CsvExporter>(); }

}  // namespace phonoscope::exporters::detail
