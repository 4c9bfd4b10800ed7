#include "app/mouth_shapes.h"

#include "face/rig.h"
#include "speechmap/visemes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phonoscope::app {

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

std::vector<char> frameShapes(const ExportInput& input, const MouthShapeOptions& options) {
  static const face::MouthModel model(face::defaultRig());
  const std::vector<std::string> known = model.rig().parameters();
  for (const std::string& name : input.parameters)
    if (std::find(known.begin(), known.end(), name) == known.end())
      throw std::runtime_error(input.source + ": track '" + name +
                               "' is not a parameter of the face rig");
  std::vector<char> shapes(input.frame_count);
  for (int f = 0; f < input.frame_count; ++f) {
    shapes[f] = classifyMouth(face::measureMouth(model, input.pose(f)), model.restWidth(), options);
    if (input.visemes.empty() || shapes[f] == 'X') continue;
    try {
      if (char hinted = hintedShape(input.visemes[f])) shapes[f] = hinted;
    } catch (const std::exception& e) {
      throw std::runtime_error(input.source + ": frame " + std::to_string(f) + ": " + e.what());
    }
  }
  return shapes;
}

std::vector<MouthCue> mouthCues(const std::vector<char>& shapes, int min_cue_frames) {
  std::vector<MouthCue> runs;
  for (int f = 0; f < int(shapes.size()); ++f) {
    if (runs.empty() || runs.back().shape != shapes[f]) runs.push_back({f, f, shapes[f]});
    runs.back().end = f + 1;
  }
  // Hold each short run into the cue before it (the first run into the next), merging
  // neighbours that end up equal.
  std::vector<MouthCue> cues;
  for (const MouthCue& run : runs) {
    bool shortRun = run.end - run.start < min_cue_frames;
    if (!cues.empty() && (shortRun || cues.back().shape == run.shape)) {
      cues.back().end = run.end;
    } else if (!cues.empty() && cues.back().end - cues.back().start < min_cue_frames) {
      cues.back() = {cues.back().start, run.end, run.shape};  // a short first cue
    } else {
      cues.push_back(run);
    }
  }
  return cues;
}

std::vector<MouthCue> mouthCues(const ExportInput& input, const MouthShapeOptions& options) {
  return mouthCues(frameShapes(input, options), options.min_cue_frames);
}

}  // namespace phonoscope::app
