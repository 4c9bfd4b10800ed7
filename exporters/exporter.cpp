#include "exporters/exporter.h"

#include "common/csv.h"
#include "exporters/detail/formats.h"
#include "face/face_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace phonoscope::exporters {

void Exporter::write(const speechmap::FrameTracks& tracks, const ExportOptions& options, std::ostream& out) const {
  if (tracks.frame_count == 0) throw std::runtime_error(options.source + ": no frames to export");
  if (tracks.tracks.empty()) throw std::runtime_error(options.source + ": no tension tracks");
  writeTracks(tracks, options, out);
}

const std::vector<std::unique_ptr<Exporter>>& exporters() {
  static const std::vector<std::unique_ptr<Exporter>> all = [] {
    std::vector<std::unique_ptr<Exporter>> v;
    for (auto make : {detail::arkitCsvExporter, detail::arkitJsonExporter, detail::csvExporter, detail::gltfExporter,
                      detail::jsonExporter, detail::mohoExporter, detail::rhubarbJsonExporter,
                      detail::rhubarbTsvExporter, detail::rhubarbXmlExporter, detail::tsvExporter,
                      detail::visemesExporter})
      v.push_back(make());
    return v;
  }();
  return all;
}

const Exporter& findExporter(const std::string& name) {
  for (const auto& e : exporters())
    if (e->name() == name) return *e;
  std::string known;
  for (const auto& e : exporters()) known += (known.empty() ? "" : ", ") + e->name();
  throw std::runtime_error("unknown export format '" + name + "' (formats: " + known + ")");
}

const Exporter* exporterForFile(const std::string& file) {
  const Exporter* best = nullptr;
  for (const auto& e : exporters()) {
    const std::string ext = e->extension();
    const bool ends = file.size() > ext.size() && file.compare(file.size() - ext.size(), ext.size(), ext) == 0;
    if (ends && (!best || ext.size() > best->extension().size())) best = e.get();
  }
  return best;
}

namespace detail {

void requireRigParameters(const speechmap::FrameTracks& tracks, const ExportOptions& options) {
  const std::vector<std::string> known = face::defaultRig().parameters();
  for (const auto& [name, values] : tracks.tracks)
    if (std::find(known.begin(), known.end(), name) == known.end())
      throw std::runtime_error(options.source + ": track '" + name + "' is not a parameter of the face rig");
}

std::vector<ArkitFrame> arkitFrames(const speechmap::FrameTracks& tracks, const ExportOptions& options) {
  static const face::MouthModel model(face::defaultRig());
  static const ArkitSolver solver(model);
  requireRigParameters(tracks, options);
  std::vector<ArkitFrame> frames;
  for (int f = 0; f < tracks.frame_count; ++f) {
    frames.push_back(solver.solve(speechmap::snapshot(tracks, f)));
    if (options.progress && f % 64 == 63) options.progress(double(f + 1) / tracks.frame_count);
  }
  return frames;
}

std::string formatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6f", std::round(value * 1e6) / 1e6);
  std::string s = text;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

void writeTrackTable(const speechmap::FrameTracks& tracks, char separator, std::ostream& out) {
  auto cell = [&](const std::string& text) { return separator == ',' ? common::csvCell(text) : text; };
  const std::vector<std::string> parameters = speechmap::parameterOrder(tracks);
  out << "frame" << separator << "time_s";
  for (const std::string& name : parameters) out << separator << cell(name);
  if (!tracks.visemes.empty()) out << separator << "viseme";
  out << "\n";
  for (int f = 0; f < tracks.frame_count; ++f) {
    out << f << separator << formatNumber(f / tracks.fps);
    for (const std::string& name : parameters) out << separator << formatNumber(tracks.tracks.at(name)[f]);
    if (!tracks.visemes.empty()) out << separator << cell(tracks.visemes[f]);
    out << "\n";
  }
}

}  // namespace detail
}  // namespace phonoscope::exporters
