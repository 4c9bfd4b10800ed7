// The review contact sheet: each key's mouth cut from the video, its traced points drawn
// and its frame number written, so the animator can spot bad keys at a glance.
#include "trace/trace.h"

#include "image/video.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phonoscope::trace {

namespace {

const image::Rgb kOuter{80, 220, 80}, kInner{255, 60, 60}, kOther{0, 200, 255}, kText{255, 255, 255};
const image::Rgb kBackground{40, 40, 40};

// Where a frame's pixel lands in a cell: p_cell = (p - origin) * zoom.
struct CellView {
  Eigen::Vector2d origin;
  double zoom;
  Eigen::Vector2d toCell(const Eigen::Vector2d& p) const { return (p - origin) * zoom; }
};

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

void drawLoop(image::Image& cell, const std::vector<Eigen::Vector2d>& points, const CellView& view,
              const image::Rgb& colour) {
  if (points.size() > 1)  // a closed loop
    for (std::size_t k = 0; k < points.size(); ++k) {
      const Eigen::Vector2d a = view.toCell(points[k]), b = view.toCell(points[(k + 1) % points.size()]);
      image::drawLine(cell, a.x(), a.y(), b.x(), b.y(), colour);
    }
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2d c = view.toCell(p);
    image::drawDot(cell, c.x(), c.y(), 2, colour);
  }
}

void label(image::Image& cell, const std::string& text, int x, int y, int size) {
  image::drawText(cell, image::TextLine(text, size, 2), x, y, kText);
}

image::Image drawCell(const image::Image& frame, const keys::MouthKey& key, double half, int width, int height) {
  if (key.points.empty()) {
    image::Image cell(width, height, kBackground);
    label(cell, "measures only", 6, height / 2 - 8, 12);
    label(cell, std::to_string(key.frame), 4, 2, 14);
    return cell;
  }
  const double zoom = width / (2 * half);
  const CellView view{mouthCentre(key) - Eigen::Vector2d(width / 2.0, height / 2.0) / zoom, zoom};
  image::Image cell = image::resampled(frame, width, height, view.origin.x(), view.origin.y(), 1 / zoom, kBackground);
  drawLoop(cell, loop(key, "outer_", 12), view, kOuter);
  drawLoop(cell, loop(key, "inner_", 8), view, kInner);
  for (const auto& [name, p] : key.points)
    if (name.rfind("outer_", 0) != 0 && name.rfind("inner_", 0) != 0 && !keys::pointAliases().count(name))
      drawLoop(cell, {p}, view, kOther);
  label(cell, std::to_string(key.frame), 4, 2, 14);
  return cell;
}

}  // namespace

void writeReviewSheet(const std::string& video, const keys::KeySet& keys, const std::string& png_path,
                      const ReviewOptions& options) {
  if (keys.keys.empty()) throw std::runtime_error(png_path + ": no keys to review");
  if (options.columns < 1 || options.cell_width < 16)
    throw std::invalid_argument("review sheet needs at least 1 column of 16 px");
  image::VideoReader capture(video);

  const int columns = std::min<int>(options.columns, int(keys.keys.size()));
  const int rows = int((keys.keys.size() + columns - 1) / columns);
  const int w = options.cell_width, h = options.cell_width * 3 / 4, gap = 2;
  image::Image sheet(columns * (w + gap) + gap, rows * (h + gap) + gap);
  const double half = halfSpan(keys);
  image::Image frame;
  int n = -1;
  for (std::size_t i = 0; i < keys.keys.size(); ++i) {
    const keys::MouthKey& key = keys.keys[i];
    while (n < key.frame) {
      if (!capture.next(frame))
        throw std::runtime_error(video + ": has no frame " + std::to_string(key.frame) + " (key " + std::to_string(i) +
                                 "; the video has " + std::to_string(n + 1) + " frames)");
      ++n;
    }
    const int r = int(i) / columns, c = int(i) % columns;
    image::paste(sheet, drawCell(frame, key, half, w, h), gap + c * (w + gap), gap + r * (h + gap));
  }
  image::writePng(sheet, png_path);
}

}  // namespace phonoscope::trace
