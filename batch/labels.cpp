// The labels of a batch clip (batch/detail/labels.h).
#include "batch/detail/labels.h"

#include "common/frames.h"
#include "common/text.h"
#include "face/identity.h"
#include "face/measurements.h"
#include "face/mouth_model.h"
#include "face/rig.h"
#include "image/image.h"
#include "image/video.h"
#include "render/variation.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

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

// What the labels see the mouth through: the mouth model of the request's character or
// identity, the front camera of its view with the variation's offset, and per output frame
// its source frame (floor(j * speed)) and the head motion at that frame's time.
struct LabelView {
  face::MouthModel model;
  render::ViewCamera camera;
  std::vector<int> sources;
  std::vector<glm::mat4> motions;
};

LabelView labelView(const pipeline::RenderRequest& request) {
  const render::ClipOptions& clip = request.clip;
  render::RenderOptions options = clip.render;
  render::applyVariation(request.variation, options);
  LabelView view{face::MouthModel(request.character ? request.character->rig : face::identityRig(request.identity)),
                 render::viewCameras(options).front(), {}, {}};
  const render::ClipFrames frames = render::clipFrames(clip);
  for (int j = 0; j < frames.output; ++j) {
    const int source = std::min(frames.source - 1, int(std::floor(j * clip.speed + 1e-9)));
    view.sources.push_back(source);
    view.motions.push_back(render::headMotionAt(request.variation, source / clip.fps));
  }
  return view;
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
  const LabelView view = labelView(request);
  nlohmann::json labels = nlohmann::json::array();
  for (std::size_t j = 0; j < view.sources.size(); ++j)
    labels.push_back(frameLabel(int(j), face::measureMouth(view.model, speechmap::snapshot(tracks, view.sources[j])),
                                view.camera, view.motions[j]));
  return labels;
}

std::vector<MouthWindow> mouthWindows(const nlohmann::json& frames, const pipeline::RenderRequest& request,
                                      const glm::ivec2& crop_size) {
  const LabelView view = labelView(request);
  const face::MouthMeasures rest = face::measureMouth(view.model, {});
  face::Vec3 centre = face::Vec3::Zero();
  for (const std::string& name : mouthPointNames()) centre += rest.points.at(name) / 20.0;
  const glm::vec4 still(float(centre.x()), float(centre.y()), float(centre.z()), 1.f);
  const glm::vec2 seen = render::projectToImage(view.camera, glm::vec3(still));
  std::vector<glm::dvec2> head;  // the head's displacement of the rest mouth's centre, per frame
  for (const glm::mat4& motion : view.motions)
    head.push_back(glm::dvec2(render::projectToImage(view.camera, glm::vec3(motion * still)) - seen));
  // The boxes as seen from the head (each less its frame's displacement): their union and
  // widest box.
  glm::dvec2 lo(1e300), hi(-1e300);
  double widest = 0;
  for (std::size_t j = 0; j < frames.size() && j < head.size(); ++j) {
    const auto& b = frames[j]["box"];
    lo = glm::min(lo, glm::dvec2(b[0].get<double>(), b[1].get<double>()) - head[j]);
    hi = glm::max(hi, glm::dvec2(b[2].get<double>(), b[3].get<double>()) - head[j]);
    widest = std::max(widest, b[2].get<double>() - b[0].get<double>());
  }
  const glm::dvec2 frame(request.clip.render.width, request.clip.render.height);
  const double aspect = double(crop_size.y) / crop_size.x;
  const double width = std::min({std::max(double(crop_size.x), 1.8 * widest), frame.x, frame.y / aspect});
  const glm::dvec2 size(width, std::min(frame.y, width * aspect));
  std::vector<MouthWindow> windows;
  for (const glm::dvec2& d : head) {
    const glm::dvec2 corner = glm::clamp(0.5 * (lo + hi) + d - 0.5 * size, glm::dvec2(0), frame - size);
    windows.push_back({hundredths(corner.x), hundredths(corner.y), hundredths(size.x), hundredths(size.y)});
  }
  return windows;
}

void writeMouthClip(const std::string& clip, const render::ClipOptions& made_with, const std::vector<MouthWindow>& windows,
                    const glm::ivec2& crop_size, const std::string& path) {
  render::ClipOptions options;
  options.render.width = crop_size.x, options.render.height = crop_size.y;
  options.fps = made_with.fps;
  options.frame_count = int(windows.size());
  options.audio = clip, options.silent = !render::clipHasSound(made_with), options.copy_sound = true;
  try {
    image::VideoReader frames(clip);
    image::Image frame;
    render::writeImageClip(
        [&](int j) {
          if (!frames.next(frame)) throw std::runtime_error("the clip ends at frame " + std::to_string(j));
          const MouthWindow& w = windows[std::size_t(j)];
          return image::resampled(frame, crop_size.x, crop_size.y, w.x, w.y, w.width / crop_size.x);
        },
        options, path);
  } catch (const std::exception& e) {
    throw std::runtime_error("the mouth clip could not be made: " +
                             common::withoutPath(common::withoutPath(e.what(), clip), path));
  }
}

}  // namespace phonoscope::batch::detail
