// Statistics of per-frame series, shared by the comparison of syncs (SPEC 7) and the
// audio-visual offset of fitted keys: Pearson correlation, at a lag and at its best lag,
// and total variation.
#pragma once

#include <vector>

namespace phonoscope::common {

// Pearson r = sum (a - mean a)(b - mean b) / sqrt(sum (a - mean a)^2 sum (b - mean b)^2)
// over i < min(|a|, |b|); 0 when either series is constant (or shorter than 2).
double pearson(const std::vector<double>& a, const std::vector<double>& b);

// Pearson r of a[i + lag] with b[i], over the i where both exist (positive lag: a lags
// behind b). NaN when fewer than 3 pairs exist.
double laggedPearson(const std::vector<double>& a, const std::vector<double>& b, int lag);

// The lag in -max_lag..max_lag with the highest laggedPearson (ties: the smaller |lag|),
// and that r; lag 0 and r 0 when no lag has 3 pairs.
struct BestLag {
  int lag = 0;
  double r = 0;
};
BestLag bestLag(const std::vector<double>& a, const std::vector<double>& b, int max_lag);

// Sum of |x[i+1] - x[i]|: how far the series moves in all.
double totalVariation(const std::vector<double>& x);

}  // namespace phonoscope::common
