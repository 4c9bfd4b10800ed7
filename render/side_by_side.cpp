// Composing panels into one frame: the source video next to the renders of each sync.
#include "render/render.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace phonoscope::render {

Image sideBySide(const std::vector<Image>& panels, const std::vector<std::string>& labels) {
  if (panels.empty()) throw std::invalid_argument("side by side: no panels");
  Image out;
  out.height = panels.front().height;
  for (const Image& p : panels) {
    if (p.height != out.height) throw std::invalid_argument("side by side: panels of different heights");
    out.width += p.width;
  }
  out.rgb.resize(std::size_t(out.width) * out.height * 3);
  int left = 0;
  for (const Image& p : panels) {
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

}  // namespace phonoscope::render
