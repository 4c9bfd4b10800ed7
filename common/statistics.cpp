#include "common/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace phonoscope::common {

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  if (n < 2) return 0;
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < n; ++i) ma += a[i], mb += b[i];
  ma /= double(n), mb /= double(n);
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  const double still = 1e-12 * double(n);  // a series that does not move correlates with nothing
  return saa > still && sbb > still ? sab / std::sqrt(saa * sbb) : 0;
}

double laggedPearson(const std::vector<double>& a, const std::vector<double>& b, int lag) {
  const long first = std::max(0, -lag);
  const long last = std::min<long>(long(b.size()), long(a.size()) - lag);
  if (last - first < 3) return std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> x(a.begin() + (first + lag), a.begin() + (last + lag));
  const std::vector<double> y(b.begin() + first, b.begin() + last);
  return pearson(x, y);
}

BestLag bestLag(const std::vector<double>& a, const std::vector<double>& b, int max_lag) {
  BestLag best{0, -2.0};
  for (int lag = -max_lag; lag <= max_lag; ++lag) {
    const double r = laggedPearson(a, b, lag);
    if (std::isnan(r)) continue;
    if (r > best.r + 1e-12 || (std::fabs(r - best.r) <= 1e-12 && std::abs(lag) < std::abs(best.lag))) best = {lag, r};
  }
  if (best.r < -1.5) best = {0, 0.0};
  return best;
}

double totalVariation(const std::vector<double>& x) {
  double sum = 0;
  for (std::size_t i = 1; i < x.size(); ++i) sum += std::fabs(x[i] - x[i - 1]);
  return sum;
}

}  // namespace phonoscope::common
