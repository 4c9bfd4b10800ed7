// The review contact sheet: each key's mouth cut from the video, its traced points drawn
// and its frame number written, so the animator can spot bad keys at a glance.
#include "trace/trace.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace phonoscope::trace {

namespace {

const cv::Scalar kOuter(80, 220, 80), kInner(60, 60, 255), kOther(255, 200, 0), kText(255, 255, 255);

// The mouth points of a key in drawing order: a closed outer loop, a closed inner loop.
std::vector<Eigen::Vector2d> loop(const keys::MouthKey& key, const char* prefix, int count) {
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < count; ++i) {
    auto it = key.points.find(prefix + std::to_string(i));
    if (it != key.points.end()) out.push_back(it->second);
  }
  return out;
}

Eigen::Vector2d mouthCentre(const keys::MouthKey& key) {
  Eigen::Vector2d sum(0, 0);
  for (const auto& [name, p] : key.points) sum += p;
  return sum / double(key.points.size());
}

// Half the cell's width in image pixels: the same zoom for every key (the median mouth
// width, with room around it), so openings compare across the sheet.
double halfSpan(const keys::KeySet& keys) {
  std::vector<double> widths;
  for (const keys::MouthKey& k : keys.keys)
    if (auto w = keys::mouthWidth(k); w && !k.points.empty()) widths.push_back(*w);
  if (widths.empty()) return 40.0;
  std::nth_element(widths.begin(), widths.begin() + widths.size() / 2, widths.end());
  return std::max(10.0, 1.1 * widths[widths.size() / 2]);
}

void drawLoop(cv::Mat& cell, const std::vector<Eigen::Vector2d>& points, const cv::Matx23d& to_cell,
              const cv::Scalar& colour) {
  std::vector<cv::Point> poly;
  for (const Eigen::Vector2d& p : points) {
    cv::Vec3d q(p.x(), p.y(), 1.0);
    cv::Vec2d c = to_cell * q;
    poly.emplace_back(int(std::lround(c[0] * 4)), int(std::lround(c[1] * 4)));  // 2 bits of sub-pixel
  }
  if (poly.size() > 1) cv::polylines(cell, poly, true, colour, 1, cv::LINE_AA, 2);
  for (const cv::Point& q : poly) cv::circle(cell, q, 2 * 4, colour, cv::FILLED, cv::LINE_AA, 2);
}

cv::Mat drawCell(const cv::Mat& frame, const keys::MouthKey& key, double half, int width, int height) {
  cv::Mat cell(height, width, CV_8UC3, cv::Scalar(40, 40, 40));
  if (!key.points.empty()) {
    Eigen::Vector2d centre = mouthCentre(key);
    double zoom = width / (2 * half);
    cv::Matx23d to_cell(zoom, 0, width / 2.0 - zoom * centre.x(), 0, zoom, height / 2.0 - zoom * centre.y());
    cv::warpAffine(frame, cell, to_cell, cell.size(), cv::INTER_CUBIC, cv::BORDER_CONSTANT, cv::Scalar(40, 40, 40));
    drawLoop(cell, loop(key, "outer_", 12), to_cell, kOuter);
    drawLoop(cell, loop(key, "inner_", 8), to_cell, kInner);
    for (const auto& [name, p] : key.points)
      if (name.rfind("outer_", 0) != 0 && name.rfind("inner_", 0) != 0 && !keys::pointAliases().count(name))
        drawLoop(cell, {p}, to_cell, kOther);
  } else {
    cv::putText(cell, "measures only", {6, height / 2}, cv::FONT_HERSHEY_SIMPLEX, 0.4, kText, 1, cv::LINE_AA);
  }
  std::string label = std::to_string(key.frame);
  cv::putText(cell, label, {5, 16}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(cell, label, {5, 16}, cv::FONT_HERSHEY_SIMPLEX, 0.5, kText, 1, cv::LINE_AA);
  return cell;
}

}  // namespace

void writeReviewSheet(const std::string& video, const keys::KeySet& keys, const std::string& png_path,
                      const ReviewOptions& options) {
  if (keys.keys.empty()) throw std::runtime_error(png_path + ": no keys to review");
  if (options.columns < 1 || options.cell_width < 16)
    throw std::invalid_argument("review sheet needs at least 1 column of 16 px");
  if (!std::filesystem::is_regular_file(video)) throw std::runtime_error(video + ": video not found");
  cv::VideoCapture capture(video, cv::CAP_FFMPEG);
  if (!capture.isOpened()) throw std::runtime_error(video + ": cannot be read as video (corrupt or unsupported)");

  const int columns = std::min<int>(options.columns, int(keys.keys.size()));
  const int rows = int((keys.keys.size() + columns - 1) / columns);
  const int w = options.cell_width, h = options.cell_width * 3 / 4, gap = 2;
  cv::Mat sheet(rows * (h + gap) + gap, columns * (w + gap) + gap, CV_8UC3, cv::Scalar(0, 0, 0));
  const double half = halfSpan(keys);
  cv::Mat frame;
  int n = -1;
  for (size_t i = 0; i < keys.keys.size(); ++i) {
    const keys::MouthKey& key = keys.keys[i];
    while (n < key.frame) {
      if (!capture.read(frame))
        throw std::runtime_error(video + ": has no frame " + std::to_string(key.frame) + " (key " +
                                 std::to_string(i) + "; the video has " + std::to_string(n + 1) + " frames)");
      ++n;
    }
    if (frame.channels() == 1) cv::cvtColor(frame, frame, cv::COLOR_GRAY2BGR);
    if (frame.channels() == 4) cv::cvtColor(frame, frame, cv::COLOR_BGRA2BGR);
    cv::Mat cell = drawCell(frame, key, half, w, h);
    int r = int(i) / columns, c = int(i) % columns;
    cell.copyTo(sheet(cv::Rect(gap + c * (w + gap), gap + r * (h + gap), w, h)));
  }
  if (!cv::imwrite(png_path, sheet)) throw std::runtime_error(png_path + ": cannot write the review sheet");
}

}  // namespace phonoscope::trace
