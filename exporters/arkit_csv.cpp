// ARKit blendshape weights per frame in the column layout of Live Link Face's CSV
// recordings (what Unreal's LiveLinkFaceImporter, Blender and Maya importers read):
// Timecode (HH:MM:SS:FF.mmm at the tracks' rate), BlendShapeCount (61), the 52 shapes
// capitalised (EyeBlinkLeft, ..., TongueOut), then the head and eye rotations (HeadYaw ..
// RightEyeRoll), which the face does not turn: 0.
#include "exporters/detail/formats.h"

#include <cmath>
#include <cstdio>

namespace phonoscope::exporters::detail {
namespace {

const char* const kRotations[] = {"HeadYaw",      "HeadPitch",     "HeadRoll",     "LeftEyeYaw",  "LeftEyePitch",
                                  "LeftEyeRoll",  "RightEyeYaw",   "RightEyePitch", "RightEyeRoll"};

// Frame f as Live Link's timecode: hours, minutes, seconds, the frame within the second at
// the nominal rate and the subframe in thousandths.
std::string timecode(int f, double fps) {
  const double nominal = std::max(1.0, std::round(fps));
  const double t = f / fps, whole = std::floor(t + 1e-9);
  const double frames = std::max(0.0, (t - whole) * nominal);
  const int frame = int(std::floor(frames + 1e-6)), sub = int(std::lround((frames - frame) * 1000)) % 1000;
  const long s = long(whole);
  char text[48];
  std::snprintf(text, sizeof text, "%02ld:%02ld:%02ld:%02d.%03d", s / 3600, s / 60 % 60, s % 60, frame, sub);
  return text;
}

class ArkitCsvExporter : public Exporter {
 public:
  std::string name() const override { return "arkit"; }
  std::string extension() const override { return ".arkit.csv"; }
  std::string description() const override {
    return "ARKit's 52 blendshape weights per frame, as Live Link Face CSV (solved from the model's mouth)";
  }

 protected:
  void writeTracks(const speechmap::FrameTracks& tracks, const ExportOptions& options,
                   std::ostream& out) const override {
    const std::vector<ArkitFrame> frames = arkitFrames(tracks, options);
    out << "Timecode,BlendShapeCount";
    for (std::string name : arkitNames()) out << "," << char(std::toupper(name[0])) << name.substr(1);
    for (const char* rotation : kRotations) out << "," << rotation;
    out << "\n";
    for (int f = 0; f < tracks.frame_count; ++f) {
      out << timecode(f, tracks.fps) << "," << kArkitCount + std::size(kRotations);
      for (double w : frames[f].weights) out << "," << formatNumber(w);
      for (std::size_t r = 0; r < std::size(kRotations); ++r) out << ",0";
      out << "\n";
    }
  }
};

}  // namespace

std::unique_ptr<Exporter> arkitCsvExporter() { return std::make_unique<ArkitCsvExporter>(); }

}  // namespace phonoscope::exporters::detail
