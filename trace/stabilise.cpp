// Temporal stabilisation of traced points: a bilateral filter in time (Tomasi & Manduchi's
// edge-preserving filter, applied along the frame axis). For frame t, over k in
// [-radius, radius]: p'(t) = sum w_k p(t+k) / sum w_k with
// w_k = exp(-k^2 / (2 time_sigma^2)) * exp(-|p(t+k) - p(t)|^2 / (2 (range_sigma * scale)^2)).
#include "trace/trace.h"

#include <cmath>

namespace phonoscope::trace {

namespace {

std::vector<Eigen::Vector2d> bilateral(const std::vector<Eigen::Vector2d>& track, double range_px,
                                       const StabiliserOptions& o) {
  if (!(range_px > 0) || o.radius <= 0 || !(o.time_sigma > 0)) return track;
  std::vector<Eigen::Vector2d> out(track.size());
  const int n = int(track.size());
  for (int t = 0; t < n; ++t) {
    Eigen::Vector2d sum(0, 0);
    double total = 0;
    for (int k = std::max(-o.radius, -t); k <= std::min(o.radius, n - 1 - t); ++k) {
      double d2 = (track[t + k] - track[t]).squaredNorm();
      double w = std::exp(-k * k / (2 * o.time_sigma * o.time_sigma) - d2 / (2 * range_px * range_px));
      sum += w * track[t + k];
      total += w;
    }
    out[t] = sum / total;
  }
  return out;
}

// Distance between the eye centres (dlib 36-41 and 42-47).
double eyeDistance(const TracedFrame& f) {
  Eigen::Vector2d r(0, 0), l(0, 0);
  for (int i = 0; i < 6; ++i) r += f.points[36 + i], l += f.points[42 + i];
  return (l - r).norm() / 6.0;
}

}  // namespace

std::vector<double> stabiliseTrack(const std::vector<double>& track, double scale,
                                   const StabiliserOptions& options) {
  std::vector<Eigen::Vector2d> points;
  for (double x : track) points.emplace_back(x, 0.0);
  std::vector<double> out;
  for (const Eigen::Vector2d& p : bilateral(points, options.range_sigma * scale, options)) out.push_back(p.x());
  return out;
}

void stabilise(std::vector<TracedFrame>& frames, const StabiliserOptions& options) {
  for (size_t begin = 0; begin < frames.size();) {
    if (!frames[begin].found) {
      ++begin;
      continue;
    }
    size_t end = begin;
    double scale = 0;
    while (end < frames.size() && frames[end].found) scale += eyeDistance(frames[end++]);
    scale /= double(end - begin);
    for (int i = 0; i < 68; ++i) {
      std::vector<Eigen::Vector2d> track;
      for (size_t t = begin; t < end; ++t) track.push_back(frames[t].points[i]);
      track = bilateral(track, options.range_sigma * scale, options);
      for (size_t t = begin; t < end; ++t) frames[t].points[i] = track[t - begin];
    }
    begin = end;
  }
}

}  // namespace phonoscope::trace
