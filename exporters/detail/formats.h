// Internal to the exporters: each format's exporter, and what the formats share.
#pragma once

#include "exporters/blendshapes.h"
#include "exporters/exporter.h"

#include <memory>
#include <string>

namespace phonoscope::exporters::detail {

std::unique_ptr<Exporter> jsonExporter();
std::unique_ptr<Exporter> tsvExporter();
std::unique_ptr<Exporter> csvExporter();
std::unique_ptr<Exporter> rhubarbTsvExporter();
std::unique_ptr<Exporter> rhubarbJsonExporter();
std::unique_ptr<Exporter> rhubarbXmlExporter();
std::unique_ptr<Exporter> mohoExporter();
std::unique_ptr<Exporter> gltfExporter();
std::unique_ptr<Exporter> arkitCsvExporter();
std::unique_ptr<Exporter> arkitJsonExporter();
std::unique_ptr<Exporter> visemesExporter();

// Throws "source: track 'NAME' is not a parameter of the face rig" for a track the
// default rig lacks.
void requireRigParameters(const speechmap::FrameTracks& tracks, const ExportOptions& options);

// The ARKit weights of every frame, solved on the default face (progress reported 0..1).
// Throws "source: ..." for a track the rig lacks.
std::vector<ArkitFrame> arkitFrames(const speechmap::FrameTracks& tracks, const ExportOptions& options);

// Numbers as text: rounded to 1e-6 (the tracks file's precision), no trailing zeros.
std::string formatNumber(double value);

// The tracks as a table, one row per frame: a header line `frame time_s <parameters...>
// [viseme]`, then the values, cells split by `separator` (CSV cells quoted where RFC 4180
// needs it).
void writeTrackTable(const speechmap::FrameTracks& tracks, char separator, std::ostream& out);

}  // namespace phonoscope::exporters::detail
