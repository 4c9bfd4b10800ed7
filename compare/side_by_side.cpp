#include "compare/side_by_side.h"

#include "audio/audio.h"
#include "common/frames.h"
#include "face/face_model.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace phonoscope::compare {
namespace {

int even(double x) { return std::max(2, 2 * int(std::lround(x / 2))); }

// The source video's frames at the clip's times, read forward once, scaled to the panel.
class SourceFrames {
 public:
  SourceFrames(const std::string& path, int height, const std::optional<PixelBox>& crop)
      : path_(path), video_(path) {
    if (!video_.isOpened()) throw std::runtime_error(path + ": not a video OpenCV reads");
    fps_ = video_.get(cv::CAP_PROP_FPS);
    if (!(fps_ > 0)) throw std::runtime_error(path + ": the video has no frame rate");
    const double w = video_.get(cv::CAP_PROP_FRAME_WIDTH), h = video_.get(cv::CAP_PROP_FRAME_HEIGHT);
    if (!(w > 0 && h > 0)) throw std::runtime_error(path + ": the video has no frame size");
    const PixelBox box = crop.value_or(PixelBox{0, 0, w, h});
    crop_ = cv::Rect(cv::Rect2d(box.x, box.y, box.width, box.height)) & cv::Rect(0, 0, int(w), int(h));
    if (crop_.width < 2 || crop_.height < 2) throw std::runtime_error(path + ": the crop is outside the frame");
    size_ = {even(height * double(crop_.width) / crop_.height), height};
  }
  cv::Size size() const { return size_; }

  // The frame showing at time_s (the last one once the video has ended).
  render::Image at(double time_s) {
    const int wanted = int(std::floor(time_s * fps_ + 1e-6));
    while (index_ < wanted || last_.empty()) {
      cv::Mat frame;
      if (!video_.read(frame)) break;
      last_ = frame;
      ++index_;
    }
    if (last_.empty()) throw std::runtime_error(path_ + ": the video has no frames");
    cv::Mat scaled, rgb;
    cv::resize(last_(crop_), scaled, size_, 0, 0, size_.width > crop_.width ? cv::INTER_CUBIC : cv::INTER_AREA);
    cv::cvtColor(scaled, rgb, cv::COLOR_BGR2RGB);
    render::Image image;
    image.width = size_.width, image.height = size_.height;
    image.rgb.assign(rgb.data, rgb.data + rgb.total() * 3);
    return image;
  }

 private:
  std::string path_;
  cv::VideoCapture video_;
  double fps_ = 0;
  cv::Rect crop_;
  cv::Size size_;
  cv::Mat last_;
  int index_ = -1;  // the frame in last_
};

}  // namespace

render::Image sideBySide(const std::vector<render::Image>& panels, const std::vector<std::string>& labels) {
  if (panels.empty()) throw std::invalid_argument("side by side: no panels");
  render::Image out;
  out.height = panels.front().height;
  for (const render::Image& p : panels) {
    if (p.height != out.height) throw std::invalid_argument("side by side: panels of different heights");
    out.width += p.width;
  }
  out.rgb.resize(std::size_t(out.width) * out.height * 3);
  int left = 0;
  for (const render::Image& p : panels) {
    for (int y = 0; y < p.height; ++y) std::memcpy(out.pixel(left, y), p.pixel(0, y), std::size_t(p.width) * 3);
    left += p.width;
  }
  cv::Mat mat(out.height, out.width, CV_8UC3, out.rgb.data());
  const double scale = std::max(0.4, out.height / 600.0);
  left = 0;
  for (std::size_t k = 0; k < panels.size(); ++k) {
    if (k < labels.size() && !labels[k].empty()) {
      const cv::Point origin(left + 8, int(34 * scale));
      cv::putText(mat, labels[k], origin, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(20, 20, 20), 4, cv::LINE_AA);
      cv::putText(mat, labels[k], origin, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    }
    left += panels[k].width;
  }
  return out;
}

void writeSideBySide(const std::vector<speechmap::FrameTracks>& syncs, const std::vector<std::string>& names,
                     const SideBySideOptions& options, const std::string& path) {
  if (syncs.empty()) throw std::invalid_argument("side by side: no syncs");
  SourceFrames source(options.source, options.panel_height, options.source_crop);
  render::RenderOptions panel;
  panel.width = source.size().width;
  panel.height = source.size().height;
  panel.view = options.view;
  render::Renderer renderer(panel);
  const face::FaceModel model = face::defaultFace();

  render::ClipOptions clip;
  clip.fps = syncs.front().fps;
  clip.audio = options.audio.empty() ? options.source : options.audio;
  clip.frame_count = common::frameCount(audio::readSoundTrack(clip.audio).duration_s(), clip.fps);
  clip.render = panel;
  clip.render.width = panel.width * int(1 + syncs.size());
  clip.format = render::clipFormatFor(path);
  clip.progress = options.progress;
  std::vector<std::string> labels = {"actor"};
  labels.insert(labels.end(), names.begin(), names.end());
  render::writeImageClip(
      [&](int frame) {
        std::vector<render::Image> panels = {source.at(frame / clip.fps)};
        for (const auto& sync : syncs) {
          if (renderer.pending() == renderer.capacity()) panels.push_back(renderer.collect());
          renderer.submit(face::poseMesh(model, speechmap::snapshot(sync, frame)));
        }
        while (renderer.pending() > 0) panels.push_back(renderer.collect());
        return sideBySide(panels, labels);
      },
      clip, path);
}

}  // namespace phonoscope::compare
