#include "compare/side_by_side.h"

#include "audio/audio.h"
#include "common/frames.h"
#include "face/face_model.h"

#include "image/video.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phonoscope::compare {
namespace {

int even(double x) { return std::max(2, 2 * int(std::lround(x / 2))); }

// A crop of `box` within a frame of `info`, as whole pixels; throws when it misses the frame.
image::Crop cropOf(const PixelBox& box, const image::VideoInfo& info, const std::string& path) {
  const int x0 = std::max(0, int(std::lround(box.x))), y0 = std::max(0, int(std::lround(box.y)));
  const int x1 = std::min(info.width, int(std::lround(box.x + box.width)));
  const int y1 = std::min(info.height, int(std::lround(box.y + box.height)));
  if (x1 - x0 < 2 || y1 - y0 < 2) throw std::runtime_error(path + ": the crop is outside the frame");
  return {x0, y0, x1 - x0, y1 - y0};
}

// The source video's frames at the clip's times, read forward once, cropped and scaled to
// the panel by ffmpeg.
class SourceFrames {
 public:
  SourceFrames(const std::string& path, int height, const std::optional<PixelBox>& crop) {
    const image::VideoInfo info = image::probeVideo(path);
    const image::Crop area = cropOf(crop.value_or(PixelBox{0, 0, double(info.width), double(info.height)}), info, path);
    image::VideoFormat format;
    if (crop) format.crop = area;
    format.width = even(height * double(area.width) / area.height), format.height = height;
    video_ = std::make_unique<image::VideoReader>(path, format);
    path_ = path;
  }
  int width() const { return video_->width(); }
  int height() const { return video_->height(); }

  // The frame showing at time_s (the last one once the video has ended).
  const image::Image& at(double time_s) {
    const int wanted = int(std::floor(time_s * video_->info().fps + 1e-6));
    while (index_ < wanted || index_ < 0) {
      if (!video_->next(next_)) break;
      std::swap(last_, next_);
      ++index_;
    }
    if (index_ < 0) throw std::runtime_error(path_ + ": the video has no frames");
    return last_;
  }

 private:
  std::string path_;
  std::unique_ptr<image::VideoReader> video_;
  image::Image last_, next_;
  int index_ = -1;  // the frame in last_
};

// Panels of equal height next to each other, each labelled at its top left.
class PanelRow {
 public:
  PanelRow(const std::vector<std::string>& labels, int height) {
    const int size = std::max(11, int(std::lround(height / 600.0 * 30)));
    for (const std::string& l : labels) labels_.emplace_back(l, size, 2);
  }

  image::Image compose(const std::vector<image::Image>& panels) const {
    int width = 0;
    for (const image::Image& p : panels) width += p.width;
    image::Image out(width, panels.front().height);
    int left = 0;
    for (std::size_t k = 0; k < panels.size(); ++k) {
      image::paste(out, panels[k], left, 0);
      if (k < labels_.size()) image::drawText(out, labels_[k], left + 6, 6, {255, 255, 255});
      left += panels[k].width;
    }
    return out;
  }

 private:
  std::vector<image::TextLine> labels_;
};

}  // namespace

void writeSideBySide(const std::vector<speechmap::FrameTracks>& syncs, const std::vector<std::string>& names,
                     const SideBySideOptions& options, const std::string& path) {
  if (syncs.empty()) throw std::invalid_argument("side by side: no syncs");
  SourceFrames source(options.source, options.panel_height, options.source_crop);
  render::RenderOptions panel;
  panel.width = source.width();
  panel.height = source.height();
  panel.view = options.view;
  render::Renderer renderer(panel);
  const face::Character model = options.character ? *options.character : face::defaultCharacter();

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
  const PanelRow row(labels, panel.height);
  render::writeImageClip(
      [&](int frame) {
        std::vector<render::Image> panels = {source.at(frame / clip.fps)};
        for (const auto& sync : syncs) {
          if (renderer.pending() == renderer.capacity()) panels.push_back(renderer.collect());
          renderer.submit(face::poseCharacter(model, speechmap::snapshot(sync, frame)));
        }
        while (renderer.pending() > 0) panels.push_back(renderer.collect());
        return row.compose(panels);
      },
      clip, path);
}

}  // namespace phonoscope::compare
