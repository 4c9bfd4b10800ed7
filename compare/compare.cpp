#include "compare/compare.h"

#include "common/statistics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phonoscope::compare {

namespace {

double meanAbsDifference(const std::vector<double>& a, const std::vector<double>& b, size_t n) {
  double sum = 0;
  for (size_t i = 0; i < n; ++i) sum += std::abs(a[i] - b[i]);
  return sum / n;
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
  s.opening_r = common::pearson(a, b);
  const common::BestLag lag = common::bestLag(a, b, options.max_lag_frames);
  s.best_lag_frames = lag.lag, s.best_lag_r = lag.r;
  const double reference_variation = common::totalVariation(b);
  s.over_articulation = reference_variation > 0 ? common::totalVariation(a) / reference_variation : 0;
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

}  // namespace phonoscope::compare
