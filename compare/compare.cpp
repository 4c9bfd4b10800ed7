#include "compare/compare.h"

#include "common/statistics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phonoscope::compare {

namespace {

double meanAbsDifference(const std::vector<double>& a, const std::vector<double>& b, const std::vector<std::size_t>& frames) {
  double sum = 0;
  for (std::size_t i : frames) sum += std::abs(a[i] - b[i]);
  return frames.empty() ? 0 : sum / double(frames.size());
}

std::vector<double> pick(const std::vector<double>& v, const std::vector<std::size_t>& frames) {
  std::vector<double> out;
  for (std::size_t i : frames) out.push_back(v[i]);
  return out;
}

SubsetScore subsetScore(const MouthSeries& candidate, const MouthSeries& reference,
                        const std::vector<std::size_t>& frames, double rest_width_mm) {
  SubsetScore s;
  s.frames = int(frames.size());
  s.width_error_pct = 100 * meanAbsDifference(candidate.width_mm, reference.width_mm, frames) / rest_width_mm;
  s.opening_error_pct = 100 * meanAbsDifference(candidate.opening_mm, reference.opening_mm, frames) / rest_width_mm;
  s.opening_r = common::pearson(pick(candidate.opening_mm, frames), pick(reference.opening_mm, frames));
  return s;
}

// The share of bilabials with a sealed frame within the tolerance (and how many counted).
double sealedShare(const std::vector<double>& opening, const std::vector<int>& bilabials, const CompareOptions& o,
                   int& counted) {
  int hits = 0;
  counted = 0;
  const int n = int(opening.size());
  for (int f : bilabials) {
    if (f < 0 || f >= n) continue;
    ++counted;
    const int lo = std::max(0, f - o.closure_tolerance), hi = std::min(n - 1, f + o.closure_tolerance);
    if (*std::min_element(opening.begin() + lo, opening.begin() + hi + 1) <= o.sealed_mm) ++hits;
  }
  return counted ? double(hits) / counted : 0;
}

}  // namespace

SyncScore compareSync(const MouthSeries& candidate, const MouthSeries& reference,
                      const std::vector<int>& bilabial_frames, const CompareOptions& options,
                      const std::vector<int>& key_frames) {
  if (std::abs(candidate.fps - reference.fps) > 1e-9)
    throw std::invalid_argument("frame rates differ: candidate " + std::to_string(candidate.fps) +
                                " fps, reference " + std::to_string(reference.fps) + " fps");
  const std::size_t n = std::min({candidate.opening_mm.size(), reference.opening_mm.size(),
                                  candidate.width_mm.size(), reference.width_mm.size()});
  if (n < 3) throw std::invalid_argument("fewer than 3 common frames to compare");
  std::vector<std::size_t> all, between;
  for (std::size_t i = 0; i < n; ++i) {
    all.push_back(i);
    if (std::find(key_frames.begin(), key_frames.end(), int(i)) == key_frames.end()) between.push_back(i);
  }
  SyncScore s;
  const SubsetScore whole = subsetScore(candidate, reference, all, options.rest_width_mm);
  s.frames = whole.frames;
  s.width_error_pct = whole.width_error_pct, s.opening_error_pct = whole.opening_error_pct;
  s.opening_r = whole.opening_r;
  s.between_keys = subsetScore(candidate, reference, between, options.rest_width_mm);
  const std::vector<double> a = pick(candidate.opening_mm, all), b = pick(reference.opening_mm, all);
  const common::BestLag lag = common::bestLag(a, b, options.max_lag_frames);
  s.best_lag_frames = lag.lag, s.best_lag_r = lag.r;
  const double reference_variation = common::totalVariation(b);
  s.over_articulation = reference_variation > 0 ? common::totalVariation(a) / reference_variation : 0;
  s.closure_hit_rate = sealedShare(a, bilabial_frames, options, s.closures);
  return s;
}

}  // namespace phonoscope::compare
