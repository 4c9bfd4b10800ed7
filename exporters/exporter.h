// Exports of tension tracks to the tools animators already use (`phonoscope export`): the
// tensions as JSON, TSV or CSV; mouth cues for 2D rigs (Rhubarb Lip Sync TSV and JSON, Moho
// switch data); the animated face for 3D tools (binary glTF). One Exporter per format, in
// a file of its own, writing to a stream. Uses: common, face, speechmap (the tracks model).
#pragma once

#include "speechmap/tracks.h"

#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace phonoscope::face {
struct Character;
}

namespace phonoscope::exporters {

// How mouth shapes are named in Moho switch data.
enum class ShapeNames {
  Rhubarb,       // A-H, X
  PrestonBlair,  // MBP, etc, E, AI, O, U, FV, L, rest (Rhubarb's --datUsePrestonBlair)
};

// How glTF's morph targets are made and named.
enum class MorphTargets {
  Parameters,  // one per tension track, named after it (with in-betweens)
  Arkit,       // ARKit's 52, named as ARKit, weights solved per frame (exporters/blendshapes.h)
};

struct ExportOptions {
  std::string source;                    // the tracks' file, for messages
  std::string sound_file;                // named in Rhubarb JSON and XML metadata; may be empty
  std::string extended_shapes = "GHX";   // Rhubarb's shapes beyond A-F the rig has (its
                                         // --extendedShapes): without G or H a frame keeps its
                                         // measured shape, without X rest is A
  ShapeNames shape_names = ShapeNames::Rhubarb;
  MorphTargets morph_targets = MorphTargets::Parameters;  // glTF
  int in_betweens = 1;                   // glTF: morph targets per parameter that is not linear
                                         // in its tension (1: one target per parameter)
  std::function<void(double)> progress;  // 0..1 during long exports; may be empty
  std::shared_ptr<const face::Character> character;  // glTF: the head to export (none: the default face)
};

class Exporter {
 public:
  virtual ~Exporter() = default;
  virtual std::string name() const = 0;         // the --format value, e.g. "rhubarb-tsv"
  virtual std::string extension() const = 0;    // the file extension that names it, e.g. ".rhubarb.tsv"
  virtual std::string description() const = 0;  // one line for --help
  // Writes the file's bytes (text or binary). Throws "source: problem" for tracks the
  // format cannot hold (no frames, no tracks, a parameter the face does not have).
  void write(const speechmap::FrameTracks& tracks, const ExportOptions& options, std::ostream& out) const;

 protected:
  virtual void writeTracks(const speechmap::FrameTracks& tracks, const ExportOptions& options,
                           std::ostream& out) const = 0;
};

// Every format, by name.
const std::vector<std::unique_ptr<Exporter>>& exporters();
// The exporter for a --format value; throws std::runtime_error listing the formats.
const Exporter& findExporter(const std::string& name);
// The exporter whose extension ends `file`, the longest that does (".rhubarb.tsv" before
// ".tsv"); null when none does.
const Exporter* exporterForFile(const std::string& file);

}  // namespace phonoscope::exporters
