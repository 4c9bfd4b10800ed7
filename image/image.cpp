#include "image/image.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phonoscope::image {

Image::Image(int w, int h, Rgb fill) : width(w), height(h) {
  if (w < 0 || h < 0 || w > kMaxSide || h > kMaxSide || (long long)w * h > kMaxPixels)
    throw std::runtime_error("image of " + std::to_string(w) + "x" + std::to_string(h) + " pixels: past the limit of " +
                             std::to_string(kMaxSide) + " a side");
  rgb.resize(std::size_t(w) * h * 3);
  for (std::size_t i = 0; i < rgb.size(); i += 3) rgb[i] = fill[0], rgb[i + 1] = fill[1], rgb[i + 2] = fill[2];
}

void blend(Image& image, int x, int y, const Rgb& colour, double coverage) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height || !(coverage > 0)) return;
  const double a = std::min(coverage, 1.0);
  std::uint8_t* p = image.pixel(x, y);
  for (int c = 0; c < 3; ++c) p[c] = std::uint8_t(std::lround(p[c] + a * (colour[c] - p[c])));
}

namespace {

// Coverage of a pixel whose centre lies `distance` from the edge of a shape (negative:
// inside): a one-pixel ramp across the edge.
double edgeCoverage(double distance) { return std::clamp(0.5 - distance, 0.0, 1.0); }

}  // namespace

void drawLine(Image& image, double x0, double y0, double x1, double y1, const Rgb& colour, double width) {
  const double r = width / 2, dx = x1 - x0, dy = y1 - y0, length2 = dx * dx + dy * dy;
  const int left = int(std::floor(std::min(x0, x1) - r - 1)), right = int(std::ceil(std::max(x0, x1) + r + 1));
  const int top = int(std::floor(std::min(y0, y1) - r - 1)), bottom = int(std::ceil(std::max(y0, y1) + r + 1));
  for (int y = std::max(top, 0); y <= std::min(bottom, image.height - 1); ++y)
    for (int x = std::max(left, 0); x <= std::min(right, image.width - 1); ++x) {
      const double px = x + 0.5 - x0, py = y + 0.5 - y0;
      const double t = length2 > 0 ? std::clamp((px * dx + py * dy) / length2, 0.0, 1.0) : 0.0;
      const double distance = std::hypot(px - t * dx, py - t * dy) - r;
      blend(image, x, y, colour, edgeCoverage(distance));
    }
}

void drawDot(Image& image, double x, double y, double r, const Rgb& colour) { drawLine(image, x, y, x, y, colour, 2 * r); }

Image resampled(const Image& source, int width, int height, double origin_x, double origin_y, double scale,
                const Rgb& background) {
  Image out(width, height, background);
  auto sample = [&](int x, int y, int c) -> double {
    if (x < 0 || y < 0 || x >= source.width || y >= source.height) return background[c];
    return source.pixel(x, y)[c];
  };
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      // The source position of this pixel's centre, in pixel-centre coordinates.
      const double sx = origin_x + (x + 0.5) * scale - 0.5, sy = origin_y + (y + 0.5) * scale - 0.5;
      const int ix = int(std::floor(sx)), iy = int(std::floor(sy));
      const double fx = sx - ix, fy = sy - iy;
      for (int c = 0; c < 3; ++c) {
        const double top = sample(ix, iy, c) * (1 - fx) + sample(ix + 1, iy, c) * fx;
        const double bottom = sample(ix, iy + 1, c) * (1 - fx) + sample(ix + 1, iy + 1, c) * fx;
        out.pixel(x, y)[c] = std::uint8_t(std::lround(top * (1 - fy) + bottom * fy));
      }
    }
  return out;
}

void paste(Image& image, const Image& part, int x, int y) {
  for (int row = std::max(0, -y); row < part.height && y + row < image.height; ++row) {
    const int from = std::max(0, -x), to = std::min(part.width, image.width - x);
    if (to > from) std::copy(part.pixel(from, row), part.pixel(from, row) + 3 * (to - from), image.pixel(x + from, y + row));
  }
}

}  // namespace phonoscope::image
