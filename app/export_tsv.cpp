// Tension tracks as TSV: one row per frame, one column per parameter (spreadsheets,
// After Effects expressions, scripts).
#include "app/exporter.h"

namespace phonoscope::app {
namespace {

class TsvExporter : public Exporter {
 public:
  std::string name() const override { return "tsv"; }
  std::string extension() const override { return ".tsv"; }
  std::string description() const override {
    return "tensions per frame, tab-separated (frame, time_s, one column per parameter)";
  }
  std::string write(const ExportInput& input) const override { return trackTable(input, '\t'); }
};

PHONOSCOPE_EXPORTER(TsvExporter);

}  // namespace
}  // namespace phonoscope::app
