#include "compare/plot.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phonoscope::compare {

void writeOpeningPlot(const std::string& path, const MouthSeries& reference, const std::vector<MouthSeries>& candidates,
                      const std::vector<std::string>& names, const std::vector<int>& accents) {
  const int width = 1000, height = 360, left = 50, right = 20, top = 30, bottom = 40;
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  size_t frames = reference.opening_mm.size();
  double top_mm = 1;
  for (double v : reference.opening_mm) top_mm = std::max(top_mm, v);
  for (const auto& c : candidates) for (double v : c.opening_mm) top_mm = std::max(top_mm, v);
  top_mm = std::ceil(top_mm / 5) * 5;
  auto x = [&](double f) { return left + int(f / std::max<size_t>(1, frames - 1) * (width - left - right)); };
  auto y = [&](double mm) { return height - bottom - int(mm / top_mm * (height - top - bottom)); };
  for (double mm = 0; mm <= top_mm; mm += 5) {
    cv::line(image, {left, y(mm)}, {width - right, y(mm)}, cv::Scalar(225, 225, 225));
    cv::putText(image, std::to_string(int(mm)), {8, y(mm) + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(80, 80, 80));
  }
  for (int a : accents) cv::line(image, {x(a), top}, {x(a), height - bottom}, cv::Scalar(170, 210, 250), 1);
  const cv::Scalar colours[] = {{200, 90, 30}, {40, 40, 200}, {40, 150, 40}, {150, 40, 150}};
  auto curve = [&](const std::vector<double>& v, const cv::Scalar& colour, int thickness) {
    for (size_t i = 1; i < std::min(v.size(), frames); ++i)
      cv::line(image, {x(i - 1), y(v[i - 1])}, {x(i), y(v[i])}, colour, thickness, cv::LINE_AA);
  };
  curve(reference.opening_mm, cv::Scalar(0, 0, 0), 2);
  cv::putText(image, "reference (traced)", {left + 10, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0));
  for (size_t k = 0; k < candidates.size(); ++k) {
    curve(candidates[k].opening_mm, colours[k % 4], 1);
    cv::putText(image, names[k], {left + 180 + int(k) * 160, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.45, colours[k % 4]);
  }
  cv::putText(image, "mouth opening (mm) per frame; accents in orange", {left, height - 12},
              cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(80, 80, 80));
  if (!cv::imwrite(path, image)) throw std::runtime_error(path + ": cannot write the plot");
}

}  // namespace phonoscope::compare
