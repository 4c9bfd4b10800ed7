#include "speechmap/compare.h"

#include "face/measurements.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace phonoscope::speechmap {

MouthSeries measureTracks(const FrameTracks& tracks, const face::MouthModel& model) {
  MouthSeries s;
  s.fps = tracks.fps;
  for (int f = 0; f < tracks.frame_count; ++f) {
    const face::MouthMeasures m = face::measureMouth(model, snapshot(tracks, f));
    s.width_mm.push_back(m.width_mm);
    s.opening_mm.push_back(m.height_mm);
  }
  return s;
}

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const size_t n = std::min(a.size(), b.size());
  if (n < 2) return 0;
  double ma = std::accumulate(a.begin(), a.begin() + n, 0.0) / n;
  double mb = std::accumulate(b.begin(), b.begin() + n, 0.0) / n;
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < n; ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0;
}

double totalVariation(const std::vector<double>& x) {
  double sum = 0;
  for (size_t i = 1; i < x.size(); ++i) sum += std::abs(x[i] - x[i - 1]);
  return sum;
}

namespace {

double meanAbsDifference(const std::vector<double>& a, const std::vector<double>& b, size_t n) {
  double sum = 0;
  for (size_t i = 0; i < n; ++i) sum += std::abs(a[i] - b[i]);
  return sum / n;
}

// Correlation of candidate[i + lag] with reference[i] over the frames both have.
double laggedPearson(const std::vector<double>& candidate, const std::vector<double>& reference,
                     int lag, size_t n) {
  std::vector<double> a, b;
  for (size_t i = 0; i < n; ++i) {
    long j = static_cast<long>(i) + lag;
    if (j < 0 || j >= static_cast<long>(n)) continue;
    a.push_back(candidate[j]);
    b.push_back(reference[i]);
  }
  return pearson(a, b);
}

}  // namespace

SyncScore compareSync(const MouthSeries& candidate, const MouthSeries& reference,
                      const std::vector<int>& bilabial_frames, const CompareOptions& options) {
  if (std::abs(candidate.fps - reference.fps) > 1e-9)
    throw std::invalid_argument("frame rates differ: candidate " + std::to_string(candidate.fps) +
                                " fps, reference " + std::to_string(reference.fps) + " fps");
  const size_t n = std::min({candidate.opening_mm.size(), reference.opening_mm.size(),
                             candidate.width_mm.size(), reference.width_mm.size()});
  if (n < 3) throw std::invalid_argument("fewer than 3 common frames to compare");
  SyncScore s;
  s.frames = static_cast<int>(n);
  s.width_error_pct = 100 * meanAbsDifference(candidate.width_mm, reference.width_mm, n) / options.rest_width_mm;
  s.opening_error_pct = 100 * meanAbsDifference(candidate.opening_mm, reference.opening_mm, n) / options.rest_width_mm;
  std::vector<double> a(candidate.opening_mm.begin(), candidate.opening_mm.begin() + n);
  std::vector<double> b(reference.opening_mm.begin(), reference.opening_mm.begin() + n);
  s.opening_r = pearson(a, b);
  s.best_lag_r = -2;
  for (int lag = -options.max_lag_frames; lag <= options.max_lag_frames; ++lag) {
    double r = laggedPearson(a, b, lag, n);
    if (r > s.best_lag_r + 1e-12 || (std::abs(r - s.best_lag_r) <= 1e-12 && std::abs(lag) < std::abs(s.best_lag_frames)))
      s.best_lag_r = r, s.best_lag_frames = lag;
  }
  double reference_variation = totalVariation(b);
  s.over_articulation = reference_variation > 0 ? totalVariation(a) / reference_variation : 0;
  int hits = 0;
  for (int f : bilabial_frames) {
    if (f < 0 || f >= static_cast<int>(n)) continue;
    ++s.closures;
    const int lo = std::max(0, f - options.closure_tolerance);
    const int hi = std::min<int>(n - 1, f + options.closure_tolerance);
    const double candidate = *std::min_element(a.begin() + lo, a.begin() + hi + 1);
    const double actor = *std::min_element(b.begin() + lo, b.begin() + hi + 1);
    if (candidate <= actor + options.closed_mm) ++hits;
  }
  s.closure_hit_rate = s.closures ? double(hits) / s.closures : 0;
  return s;
}

}  // namespace phonoscope::speechmap
