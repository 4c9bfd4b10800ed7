#include "compare/reference.h"

#include "fitting/model_space.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phonoscope::compare {

MouthSeries referenceSeries(const keys::KeySet& keys, const face::MouthModel& model, const std::string& origin) {
  const fitting::ModelSpace space = fitting::toModelSpace(keys, model, {}, origin);
  MouthSeries s;
  s.fps = keys.fps;
  const int last = keys.keys.empty() ? -1 : keys.keys.back().frame;
  s.width_mm.assign(last + 1, std::nan(""));
  s.opening_mm.assign(last + 1, std::nan(""));
  for (const fitting::ModelKey& k : space.keys) {
    auto at = [&](const char* name) -> const Eigen::Vector2d* {
      auto it = k.points.find(name);
      return it == k.points.end() ? nullptr : &it->second;
    };
    const Eigen::Vector2d *cl = at("outer_6"), *cr = at("outer_0"), *up = at("inner_2"), *lo = at("inner_6");
    if (cl && cr) s.width_mm[k.frame] = (*cl - *cr).norm();
    else if (k.width_mm) s.width_mm[k.frame] = *k.width_mm;
    if (up && lo) s.opening_mm[k.frame] = std::max(0.0, up->y() - lo->y());
    else if (k.height_mm) s.opening_mm[k.frame] = *k.height_mm;
  }
  for (std::size_t i = 1; i < s.width_mm.size(); ++i) {
    if (std::isnan(s.width_mm[i])) s.width_mm[i] = s.width_mm[i - 1];
    if (std::isnan(s.opening_mm[i])) s.opening_mm[i] = s.opening_mm[i - 1];
  }
  for (double v : s.width_mm)
    if (std::isnan(v)) throw std::runtime_error(origin + ": the first frame has no mouth key");
  return s;
}

std::optional<PixelBox> mouthCrop(const keys::KeySet& keys) {
  if (keys.units != "px") return std::nullopt;
  std::vector<double> xs, ys, widths;
  for (const keys::MouthKey& k : keys.keys) {
    auto l = k.points.find("outer_6"), r = k.points.find("outer_0");
    if (l == k.points.end() || r == k.points.end()) continue;
    xs.push_back(0.5 * (l->second.x() + r->second.x()));
    ys.push_back(0.5 * (l->second.y() + r->second.y()));
    widths.push_back((l->second - r->second).norm());
  }
  if (widths.empty()) return std::nullopt;
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  const double w = 1.8 * median(widths), h = w / 1.25;
  return PixelBox{median(xs) - w / 2, median(ys) - h / 2, w, h};
}

}  // namespace phonoscope::compare
