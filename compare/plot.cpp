#include "compare/plot.h"

#include "image/image.h"

#include <algorithm>
#include <cmath>

namespace phonoscope::compare {
namespace {

constexpr int kWidth = 1000, kHeight = 360, kLeft = 50, kRight = 20, kTop = 30, kBottom = 40;
const image::Rgb kGrid{225, 225, 225}, kAxis{80, 80, 80}, kAccent{250, 210, 170}, kReference{0, 0, 0};
const image::Rgb kColours[] = {{30, 90, 200}, {200, 40, 40}, {40, 150, 40}, {150, 40, 150}};

// The plot's pixel axes: frames across, millimetres of opening up.
struct Axes {
  std::size_t frames;
  double top_mm;
  double x(double frame) const { return kLeft + frame / std::max<std::size_t>(1, frames - 1) * (kWidth - kLeft - kRight); }
  double y(double mm) const { return kHeight - kBottom - mm / top_mm * (kHeight - kTop - kBottom); }
};

void label(image::Image& plot, const std::string& text, int x, int baseline, const image::Rgb& colour) {
  const image::TextLine line(text, 13);
  image::drawText(plot, line, x, baseline - line.baseline(), colour);
}

void curve(image::Image& plot, const Axes& axes, const std::vector<double>& v, const image::Rgb& colour, double width) {
  for (std::size_t i = 1; i < std::min(v.size(), axes.frames); ++i)
    image::drawLine(plot, axes.x(i - 1), axes.y(v[i - 1]), axes.x(i), axes.y(v[i]), colour, width);
}

}  // namespace

void writeOpeningPlot(const std::string& path, const MouthSeries& reference, const std::vector<MouthSeries>& candidates,
                      const std::vector<std::string>& names, const std::vector<int>& accents) {
  image::Image plot(kWidth, kHeight, {255, 255, 255});
  double top_mm = 1;
  for (double v : reference.opening_mm) top_mm = std::max(top_mm, v);
  for (const auto& c : candidates)
    for (double v : c.opening_mm) top_mm = std::max(top_mm, v);
  const Axes axes{reference.opening_mm.size(), std::ceil(top_mm / 5) * 5};
  for (double mm = 0; mm <= axes.top_mm; mm += 5) {
    image::drawLine(plot, kLeft, axes.y(mm), kWidth - kRight, axes.y(mm), kGrid);
    label(plot, std::to_string(int(mm)), 8, int(axes.y(mm)) + 4, kAxis);
  }
  for (int a : accents) image::drawLine(plot, axes.x(a), kTop, axes.x(a), kHeight - kBottom, kAccent);
  curve(plot, axes, reference.opening_mm, kReference, 2);
  label(plot, "reference (traced)", kLeft + 10, 20, kReference);
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    curve(plot, axes, candidates[k].opening_mm, kColours[k % 4], 1.2);
    label(plot, names[k], kLeft + 180 + int(k) * 160, 20, kColours[k % 4]);
  }
  label(plot, "mouth opening (mm) per frame; accents in orange", kLeft, kHeight - 12, kAxis);
  image::writePng(plot, path);
}

}  // namespace phonoscope::compare
