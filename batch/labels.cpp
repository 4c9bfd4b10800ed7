// The labels of a batch clip (batch/detail/labels.h).
#include "batch/detail/labels.h"

#include "common/frames.h"
#include "common/subprocess.h"
#include "face/identity.h"
#include "face/measurements.h"
#include "face/mouth_model.h"
#include "face/rig.h"
#include "render/variation.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace phonoscope::batch::detail {
namespace {

double hundredths(double v) { return std::round(v * 100.0) / 100.0; }

nlohmann::json frameSpan(double start_s, double end_s, double fps) {
  const int first = common::frameAt(start_s, fps);
  return {first, std::max(first, common::frameCount(end_s, fps) - 1)};
}

// The model's named mouth points in the 68-point model's order: outer_0..11, inner_0..7.
std::vector<std::string> mouthPointNames() {
  std::vector<std::string> names;
  for (int i = 0; i < 12; ++i) names.push_back("outer_" + std::to_string(i));
  for (int i = 0; i < 8; ++i) names.push_back("inner_" + std::to_string(i));
  return names;
}

nlohmann::json frameLabel(int frame, const face::MouthMeasures& mouth, const render::ViewCamera& camera,
                          const glm::mat4& motion) {
  static const std::vector<std::string> names = mouthPointNames();
  nlohmann::json points = nlohmann::json::array();
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const std::string& name : names) {
    const face::Vec3& p = mouth.points.at(name);
    const glm::vec4 moved = motion * glm::vec4(float(p.x()), float(p.y()), float(p.z()), 1.f);
    const glm::vec2 q = render::projectToImage(camera, glm::vec3(moved));
    points.push_back({hundredths(q.x), hundredths(q.y)});
    x0 = std::min(x0, double(q.x)), y0 = std::min(y0, double(q.y));
    x1 = std::max(x1, double(q.x)), y1 = std::max(y1, double(q.y));
  }
  return {{"frame", frame}, {"mouth", points}, {"box", {hundredths(x0), hundredths(y0), hundredths(x1), hundredths(y1)}}};
}

}  // namespace

double microseconds(double time_s) { return std::round(time_s * 1e6) / 1e6; }

nlohmann::json timeLabels(const recognition::Alignment& alignment, double fps) {
  nlohmann::json words = nlohmann::json::array(), phones = nlohmann::json::array();
  for (const recognition::WordInterval& w : alignment.words)
    words.push_back({{"word", w.word}, {"start_s", microseconds(w.start_s)}, {"end_s", microseconds(w.end_s)},
                     {"frames", frameSpan(w.start_s, w.end_s, fps)}, {"guessed", w.guessed}});
  for (const speechmap::PhoneInterval& p : alignment.phones)
    phones.push_back({{"phone", p.phone}, {"start_s", microseconds(p.start_s)}, {"end_s", microseconds(p.end_s)},
                      {"frames", frameSpan(p.start_s, p.end_s, fps)}, {"word", p.word}});
  return {{"words", words}, {"phones", phones}};
}

nlohmann::json mouthLabels(const speechmap::FrameTracks& tracks, const pipeline::RenderRequest& request) {
  const render::ClipOptions& clip = request.clip;
  const face::MouthModel model(request.character ? request.character->rig : face::identityRig(request.identity));
  render::RenderOptions options = clip.render;
  render::applyVariation(request.variation, options);
  const render::ViewCamera camera = render::viewCameras(options).front();
  const render::ClipFrames frames = render::clipFrames(clip);
  nlohmann::json labels = nlohmann::json::array();
  for (int j = 0; j < frames.output; ++j) {
    const int source = std::min(frames.source - 1, int(std::floor(j * clip.speed + 1e-9)));
    const glm::mat4 motion = render::headMotionAt(request.variation, source / clip.fps);
    labels.push_back(frameLabel(j, face::measureMouth(model, speechmap::snapshot(tracks, source)), camera, motion));
  }
  return labels;
}

image::Crop mouthCrop(const nlohmann::json& frames, const glm::ivec2& frame_size, const glm::ivec2& crop_size) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300, widest = 0;
  for (const nlohmann::json& f : frames) {
    const auto& b = f["box"];
    x0 = std::min(x0, b[0].get<double>()), y0 = std::min(y0, b[1].get<double>());
    x1 = std::max(x1, b[2].get<double>()), y1 = std::max(y1, b[3].get<double>());
    widest = std::max(widest, b[2].get<double>() - b[0].get<double>());
  }
  const double aspect = double(crop_size.y) / crop_size.x;
  int width = std::max(crop_size.x, int(std::lround(1.8 * widest)));
  width = std::min({width, frame_size.x, int(frame_size.y / aspect)});
  const int height = std::min(frame_size.y, int(std::lround(width * aspect)));
  const auto place = [](double centre, int size, int frame) {
    return std::clamp(int(std::lround(centre - size / 2.0)), 0, frame - size);
  };
  return {place(0.5 * (x0 + x1), width, frame_size.x), place(0.5 * (y0 + y1), height, frame_size.y), width, height};
}

void writeMouthClip(const std::string& clip, const image::Crop& crop, const glm::ivec2& crop_size,
                    int frame_count, const std::string& path) {
  const std::string filter = "crop=" + std::to_string(crop.width) + ":" + std::to_string(crop.height) + ":" +
                             std::to_string(crop.x) + ":" + std::to_string(crop.y) + ",scale=" +
                             std::to_string(crop_size.x) + ":" + std::to_string(crop_size.y) + ":flags=area";
  std::vector<std::string> argv{"ffmpeg", "-hide_banner", "-loglevel", "error", "-y", "-i", clip, "-map", "0:v:0",
                                "-map", "0:a?", "-vf", filter, "-frames:v", std::to_string(frame_count)};
  const std::vector<std::string> video = render::h264Arguments();  // the clip's own encoding
  argv.insert(argv.end(), video.begin(), video.end());
  argv.insert(argv.end(), {"-c:a", "copy", "-movflags", "+faststart", "-f", "mp4", path});
  const common::ProgramResult r = common::runProgram(argv, "Debian's ffmpeg");
  if (r.status != 0) {
    const std::string line = r.err.substr(0, r.err.find('\n'));  // its last part: no temporary name
    throw std::runtime_error("the mouth clip could not be made: ffmpeg: " + line.substr(line.rfind(": ") + 1));
  }
}

}  // namespace phonoscope::batch::detail
