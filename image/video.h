// Video files decoded to frames by the ffmpeg program (any format it reads): the stream's
// frame rate, size and frame count from ffprobe (once per file and process), then the
// frames one after another through a pipe, in grey (what the face tracker sees) or RGB,
// optionally cropped and scaled by ffmpeg on the way.
#pragma once

#include "image/image.h"
#include "common/subprocess.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace phonoscope::image {

struct VideoInfo {
  double fps = 0;
  int width = 0, height = 0;
  int frame_count = 0;  // as the container states it (0: unknown)
};

// The first video stream's properties, asked of ffprobe once per file (its size and mtime)
// in a process. Throws "path: problem" for a missing file, one ffprobe cannot read, one
// without a video stream, frame rate or size.
VideoInfo probeVideo(const std::string& path);

// A region of the frame in pixels (x, y of its top left corner).
struct Crop {
  int x = 0, y = 0, width = 0, height = 0;
};

struct VideoFormat {
  bool grey = false;          // one byte a pixel (else RGB, three)
  std::optional<Crop> crop;   // applied first, clipped to the frame
  int width = 0, height = 0;  // scaled to this size after the crop (0: as it is)
};

// How a reader learns a video's properties: probeVideo, or a loaded module's host's
// probeVideo, so that a process probes each file once (probeVideo remembers its answers).
using VideoProber = VideoInfo (*)(const std::string& path);

class VideoReader {
 public:
  // Starts decoding. Throws "path: problem" as probeVideo does.
  VideoReader(const std::string& path, const VideoFormat& format = {}, VideoProber probe = probeVideo);
  const VideoInfo& info() const { return info_; }
  int width() const { return width_; }    // of the frames delivered
  int height() const { return height_; }
  // The next frame's pixels (width x height, grey or RGB); false at the end of the video.
  bool next(std::vector<std::uint8_t>& pixels);
  // The next frame as an RGB image (RGB format only).
  bool next(Image& frame);

 private:
  std::string path_;
  VideoInfo info_;
  int width_ = 0, height_ = 0, channels_ = 3;
  std::unique_ptr<common::ChildProcess> ffmpeg_;
};

}  // namespace phonoscope::image
