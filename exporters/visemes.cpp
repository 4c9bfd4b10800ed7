// The 15 Oculus (Meta) Lipsync visemes per frame as CSV, what OVRLipSync drives Unity and
// Unreal avatars with (a frame's float[15], sil to ou, summing to 1): a header `frame,
// time_s,sil,PP,FF,TH,DD,kk,CH,SS,nn,RR,aa,E,ih,oh,ou`, one row per frame; read as a Unity
// TextAsset or imported as an Unreal DataTable (the frame column names the rows). The
// weights come from the mouth measured on the model and the tracks' viseme hint
// (exporters/blendshapes.h).
#include "exporters/detail/formats.h"

#include "face/rig.h"

#include <stdexcept>

namespace phonoscope::exporters::detail {
namespace {

class VisemesExporter : public Exporter {
 public:
  std::string name() const override { return "visemes"; }
  std::string extension() const override { return ".visemes.csv"; }
  std::string description() const override {
    return "the 15 Oculus/Meta visemes (sil PP FF .. ou) per frame, weights summing to 1, as CSV";
  }

 protected:
  void writeTracks(const speechmap::FrameTracks& tracks, const ExportOptions& options,
                   std::ostream& out) const override {
    static const face::MouthModel model(face::defaultRig());
    static const VisemeWeigher weigher(model, speechmap::defaultVisemeTable());
    requireRigParameters(tracks, options);
    out << "frame,time_s";
    for (const std::string& v : ovrVisemeNames()) out << "," << v;
    out << "\n";
    for (int f = 0; f < tracks.frame_count; ++f) {
      std::array<double, kVisemeCount> w;
      try {
        w = weigher.weigh(face::measureMouth(model, speechmap::snapshot(tracks, f)),
                          tracks.visemes.empty() ? "" : tracks.visemes[f]);
      } catch (const std::exception& e) {
        throw std::runtime_error(options.source + ": frame " + std::to_string(f) + ": " + e.what());
      }
      out << f << "," << formatNumber(f / tracks.fps);
      for (double x : w) out << "," << formatNumber(x);
      out << "\n";
    }
  }
};

}  // namespace

std::unique_ptr<Exporter> visemesExporter() { return std::make_unique<VisemesExporter>(); }

}  // namespace phonoscope::exporters::detail
