// Choosing which traced frames become keys: every frame, every N frames, or the
// exposure-sheet practice of the thesis (5.3.1, 5.7): keys at the accents of the sound
// track, plus the mouth-opening extremes between them (the thesis traced about one key
// every five frames; closures as short as two frames keep this at about one in four).
#include "trace/trace.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace phonoscope::trace {

namespace {

bool hasFace(const std::vector<double>& opening, int t) {
  return t >= 0 && t < int(opening.size()) && std::isfinite(opening[t]);
}

// The face frame nearest to t within reach, or -1.
int nearestFace(const std::vector<double>& opening, int t, int reach) {
  for (int d = 0; d <= reach; ++d) {
    if (hasFace(opening, t - d)) return t - d;
    if (hasFace(opening, t + d)) return t + d;
  }
  return -1;
}

// Deviation of the opening at t from the straight line between keys a and b: what
// interpolating between them would miss there.
double deviation(const std::vector<double>& opening, int a, int b, int t) {
  double line = opening[a] + (opening[b] - opening[a]) * (t - a) / double(b - a);
  return std::abs(opening[t] - line);
}

bool isExtreme(const std::vector<double>& opening, int t) {
  double prev = hasFace(opening, t - 1) ? opening[t - 1] : opening[t];
  double next = hasFace(opening, t + 1) ? opening[t + 1] : opening[t];
  return (opening[t] >= prev && opening[t] >= next) || (opening[t] <= prev && opening[t] <= next);
}

// The face frame between keys a and b, at least min_gap from both, where interpolation
// errs most (among extremes only, if asked; on a tie the one nearest the middle); -1 if
// none. Only frames with a face are candidates.
int worstFrame(const std::vector<double>& opening, int a, int b, int min_gap, bool extremes_only, double* dev) {
  int best = -1;
  *dev = -1;
  const double mid = (a + b) / 2.0;
  for (int t = a + min_gap; t <= b - min_gap; ++t) {
    if (!hasFace(opening, t) || (extremes_only && !isExtreme(opening, t))) continue;
    double d = deviation(opening, a, b, t);
    bool tie = std::abs(d - *dev) <= 1e-9;  // equal errors: the frame nearest the middle
    if ((d > *dev && !tie) || (tie && std::abs(t - mid) < std::abs(best - mid))) *dev = d, best = t;
  }
  return best;
}

// Splits every interval of the sorted key set at its worst frame while `split` says so.
template <class Rule>
void refine(std::set<int>& keys, const std::vector<double>& opening, int min_gap, bool extremes_only, Rule split) {
  bool changed = true;
  while (changed) {
    changed = false;
    for (auto it = keys.begin(); std::next(it) != keys.end(); ++it) {
      int a = *it, b = *std::next(it);
      double dev;
      int t = worstFrame(opening, a, b, min_gap, extremes_only, &dev);
      if (t >= 0 && split(b - a, dev)) {
        keys.insert(t);
        changed = true;
      }
    }
  }
}

}  // namespace

std::vector<int> keysEvery(const std::vector<double>& opening, int n) {
  if (n < 1) throw std::invalid_argument("key spacing must be at least 1 frame, got " + std::to_string(n));
  std::vector<int> faces;
  for (int t = 0; t < int(opening.size()); ++t)
    if (hasFace(opening, t)) faces.push_back(t);
  std::vector<int> keys;
  if (faces.empty()) return keys;
  // Slot s holds the first face frame at or after first + s * n, if it comes before the next slot.
  int first = faces.front();
  for (int slot = first; slot <= faces.back(); slot += n) {
    auto it = std::lower_bound(faces.begin(), faces.end(), slot);
    if (it != faces.end() && *it < slot + n) keys.push_back(*it);
  }
  if (keys.back() != faces.back()) keys.push_back(faces.back());
  return keys;
}

std::vector<int> keysAtAccents(const std::vector<int>& accent_frames, const std::vector<double>& opening,
                               const KeySelectionOptions& o) {
  if (o.min_gap < 1 || o.max_gap < 2 * o.min_gap)
    throw std::invalid_argument("key gaps need 1 <= min_gap and 2 * min_gap <= max_gap");
  int first = nearestFace(opening, 0, int(opening.size())), last = -1;
  for (int t = int(opening.size()) - 1; t >= 0 && last < 0; --t)
    if (hasFace(opening, t)) last = t;
  if (first < 0) return {};

  // Accents first (snapped to a face frame within a frame or two, earlier one kept when
  // two fall closer than min_gap), then the clip's ends where they leave room.
  std::set<int> keys;
  auto roomFor = [&](int t) {
    auto it = keys.lower_bound(t - o.min_gap + 1);
    return it == keys.end() || *it > t + o.min_gap - 1;
  };
  std::vector<int> accents = accent_frames;
  std::sort(accents.begin(), accents.end());
  for (int a : accents) {
    int t = nearestFace(opening, a, 2);
    if (t >= 0 && roomFor(t)) keys.insert(t);
  }
  for (int t : {first, last})
    if (roomFor(t)) keys.insert(t);
  if (keys.size() < 2) return {keys.begin(), keys.end()};

  double lo = opening[first], hi = opening[first];
  for (double v : opening)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  double tolerance = o.extreme_prominence * (hi - lo);
  // The opening extremes that interpolation between the keys would miss...
  refine(keys, opening, o.min_gap, true, [&](int, double dev) { return dev > tolerance; });
  // ... and no gap longer than max_gap.
  refine(keys, opening, o.min_gap, false, [&](int gap, double) { return gap > o.max_gap; });
  return {keys.begin(), keys.end()};
}

}  // namespace phonoscope::trace
