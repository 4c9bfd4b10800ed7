// Tension tracks as CSV (RFC 4180): one row per frame, one column per parameter.
#include "app/exporter.h"

namespace phonoscope::app {
namespace {

class CsvExporter : public Exporter {
 public:
  std::string name() const override { return "csv"; }
  std::string extension() const override { return ".csv"; }
  std::string description() const override {
    return "tensions per frame, comma-separated (frame, time_s, one column per parameter)";
  }
  std::string write(const ExportInput& input) const override { return trackTable(input, ','); }
};

PHONOSCOPE_EXPORTER(CsvExporter);

}  // namespace
}  // namespace phonoscope::app
