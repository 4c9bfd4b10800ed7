#include "exporters/mouth_shapes.h"

#include "exporters/detail/formats.h"

#include "face/rig.h"
#include "speechmap/visemes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phonoscope::exporters {

char classifyMouth(const face::MouthMeasures& mouth, double rest_width_mm,
                   const MouthShapeOptions& o) {
  double width = mouth.width_mm / rest_width_mm;
  if (std::abs(mouth.width_mm - rest_width_mm) < o.rest_width_tolerance_mm &&
      mouth.height_mm < o.rest_height_tolerance_mm &&
      std::abs(mouth.protrusion_mm) < o.rest_protrusion_tolerance_mm)
    return 'X';
  if (width < o.puckered_width) return 'F';
  if (width < o.rounded_width) return 'E';
  if (mouth.height_mm < o.closed_height_mm) return 'A';
  if (mouth.height_mm >= o.wide_open_height_mm) return 'D';
  if (mouth.height_mm >= o.open_height_mm) return 'C';
  return 'B';
}

char hintedShape(const std::string& label) {
  const speechmap::VisemeTable& table = speechmap::defaultVisemeTable();
  if (label.empty()) return 0;
  std::string cls = table.classOf(label);
  if (cls.empty()) throw std::runtime_error("viseme label '" + label + "' is not a known phone or viseme class");
  for (char shape : {'G', 'H'}) {
    auto it = table.rhubarb.find(std::string(1, shape));
    if (it != table.rhubarb.end() && it->second == cls) return shape;
  }
  return 0;
}

std::vector<char> frameShapes(const speechmap::FrameTracks& tracks, const ExportOptions& export_options,
                              const MouthShapeOptions& options) {
  static const face::MouthModel model(face::defaultRig());
  detail::requireRigParameters(tracks, export_options);
  const std::string& extended = export_options.extended_shapes;
  std::vector<char> shapes(tracks.frame_count);
  face::Pose held;  // a held pose is measured once
  char heldShape = 0;
  for (int f = 0; f < tracks.frame_count; ++f) {
    face::Pose pose = speechmap::snapshot(tracks, f);
    if (f == 0 || pose != held)
      heldShape = classifyMouth(face::measureMouth(model, pose), model.restWidth(), options), held = std::move(pose);
    shapes[f] = heldShape == 'X' ? restShape(export_options) : heldShape;
    if (tracks.visemes.empty() || shapes[f] == 'X') continue;
    try {
      const char hinted = hintedShape(tracks.visemes[f]);
      if (hinted && extended.find(hinted) != std::string::npos) shapes[f] = hinted;
    } catch (const std::exception& e) {
      throw std::runtime_error(export_options.source + ": frame " + std::to_string(f) + ": " + e.what());
    }
  }
  return shapes;
}

char restShape(const ExportOptions& options) {
  return options.extended_shapes.find('X') == std::string::npos ? 'A' : 'X';
}

std::string shapeName(char shape, ShapeNames names) {
  if (names == ShapeNames::Rhubarb) return std::string(1, shape);
  static const std::string letters = "ABCDEFGHX";
  static const char* const blair[] = {"MBP", "etc", "E", "AI", "O", "U", "FV", "L", "rest"};
  return blair[letters.find(shape)];
}

namespace {

// How much a shape must be seen, for resolving short cues: closures first (a /p/ that is
// never closed reads as wrong), then the extremes of f/v, pucker and opening, down to rest.
int salience(char shape) {
  static const std::string order = "XBCEHDFGA";
  return int(order.find(shape));
}

int length(const MouthCue& c) { return c.end - c.start; }

// Merges cue i into its neighbour j, which keeps its shape.
void mergeInto(std::vector<MouthCue>& cues, size_t i, size_t j) {
  cues[j].start = std::min(cues[i].start, cues[j].start);
  cues[j].end = std::max(cues[i].end, cues[j].end);
  cues.erase(cues.begin() + i);
}

void mergeEqualNeighbours(std::vector<MouthCue>& cues) {
  for (size_t i = 1; i < cues.size();)
    if (cues[i].shape == cues[i - 1].shape) mergeInto(cues, i, i - 1);
    else ++i;
}

}  // namespace

std::vector<MouthCue> mouthCues(const std::vector<char>& shapes, int min_cue_frames) {
  std::vector<MouthCue> cues;
  for (int f = 0; f < int(shapes.size()); ++f) {
    if (cues.empty() || cues.back().shape != shapes[f]) cues.push_back({f, f, shapes[f]});
    cues.back().end = f + 1;
  }
  // Each short cue, left to right: one more salient than its neighbours takes the frames
  // it lacks from a neighbour that can spare them; otherwise it merges with its more
  // salient neighbour (the earlier one on a tie), the merged cue showing the more salient
  // of the two shapes.
  for (size_t i = 0; i < cues.size() && cues.size() > 1;) {
    const int lack = min_cue_frames - length(cues[i]);
    if (lack <= 0) {
      ++i;
      continue;
    }
    const bool hasPrev = i > 0, hasNext = i + 1 < cues.size();
    const int own = salience(cues[i].shape);
    const int prevS = hasPrev ? salience(cues[i - 1].shape) : -1;
    const int nextS = hasNext ? salience(cues[i + 1].shape) : -1;
    if (own > std::max(prevS, nextS)) {
      const bool fromNext = hasNext && length(cues[i + 1]) - lack >= min_cue_frames;
      const bool fromPrev = hasPrev && length(cues[i - 1]) - lack >= min_cue_frames;
      if (fromNext || fromPrev) {
        if (fromNext && (!fromPrev || length(cues[i + 1]) >= length(cues[i - 1]))) {
          cues[i].end += lack;
          cues[i + 1].start += lack;
        } else {
          cues[i].start -= lack;
          cues[i - 1].end -= lack;
        }
        ++i;
        continue;
      }
    }
    size_t into = (hasPrev && prevS >= nextS) ? i - 1 : i + 1;
    if (own > salience(cues[into].shape)) cues[into].shape = cues[i].shape;
    mergeInto(cues, i, into);
    mergeEqualNeighbours(cues);
    i = into < i ? into : i;  // the grown cue may still be short: look at it again
  }
  return cues;
}

std::vector<MouthCue> mouthCues(const speechmap::FrameTracks& tracks, const ExportOptions& export_options,
                                const MouthShapeOptions& options) {
  return mouthCues(frameShapes(tracks, export_options, options), options.min_cue_frames);
}

}  // namespace phonoscope::exporters
