// Exports of tension tracks to the tools animators already use (`phonoscope export`): the
// input every exporter reads (per-frame tensions, optionally a per-frame viseme hint), the
// Exporter interface, and the registry. A new format is a new app/export_<format>.cpp
// file that defines an Exporter and registers it with PHONOSCOPE_EXPORTER.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace phonoscope::app {

// Per-frame tensions: frame i is at time i / fps.
struct ExportInput {
  std::string source;                                // the tracks file's path (for messages)
  double fps = 25;
  int frame_count = 0;
  std::string method;                                // "phonetic", "fitted", "audio" or ""
  std::vector<std::string> parameters;               // track names in export order
  std::map<std::string, std::vector<double>> tracks; // frame_count values each
  std::vector<std::string> visemes;  // per frame viseme class, phone or "rhubarb:G" label
                                     // (a hint for the G and H shapes); empty when absent
  std::string sound_file;            // named in Rhubarb JSON metadata; may be empty
  int in_betweens = 1;               // glTF: morph targets per parameter that is not linear
                                     // in its tension (1: one target per parameter)
  std::function<void(double)> progress;  // 0..1 during long exports; may be empty

  double duration_s() const { return frame_count / fps; }
  std::map<std::string, double> pose(int frame) const;  // every track's value at a frame
};

// Reads a tracks file in either JSON shape and validates it (fps > 0, at least one frame,
// finite values, every track frame_count long), throwing std::runtime_error "path: problem":
//   the speech map's {"fps":25,"frame_count":N,"method":"phonetic","tracks":{"jaw":[..],..}}
//   the renderer's   {"fps":25,"frames":[{"jaw":0.3,..},..]}
// An optional "visemes":[label per frame] beside "tracks" or "frames" (or a string
// "viseme" in each frame object) is kept as the viseme hint. Parameters come in the order
// of face::mouthParameters(), then the others by name.
ExportInput parseExportInput(const std::string& text, const std::string& source);
ExportInput readExportInput(const std::string& path);

// The same motion at another frame rate: tensions interpolated linearly between the
// source frames, the viseme hint taken from the nearest earlier frame; the duration kept.
ExportInput resample(const ExportInput& input, double fps);

// One output format. write() returns the file's bytes (text or binary).
class Exporter {
 public:
  virtual ~Exporter() = default;
  virtual std::string name() const = 0;         // the --format value, e.g. "rhubarb-tsv"
  virtual std::string extension() const = 0;    // the usual file extension, e.g. ".tsv"
  virtual std::string description() const = 0;  // one line for --help
  virtual std::string write(const ExportInput& input) const = 0;
};

// Every registered exporter, by name.
const std::map<std::string, std::unique_ptr<Exporter>>& exporters();
bool registerExporter(std::unique_ptr<Exporter> exporter);
// The exporter for a --format value; throws std::runtime_error listing the formats.
const Exporter& findExporter(const std::string& name);

// Shared by the formats. Numbers as text: rounded to 1e-6 (the speech map's precision),
// no trailing zeros. The tracks as a table, one row per frame: a header line
// `frame time_s <parameters...> [viseme]`, then the values, cells split by `separator`
// (CSV cells quoted where RFC 4180 needs it).
std::string formatNumber(double value);
std::string trackTable(const ExportInput& input, char separator);

}  // namespace phonoscope::app

#define PHONOSCOPE_EXPORTER_CONCAT_(a, b) a##b
#define PHONOSCOPE_EXPORTER_CONCAT(a, b) PHONOSCOPE_EXPORTER_CONCAT_(a, b)
#define PHONOSCOPE_EXPORTER(Type)                                                  \
  static const bool PHONOSCOPE_EXPORTER_CONCAT(exporter_registered_, __LINE__) = \
      ::phonoscope::app::registerExporter(std::make_unique<Type>())
