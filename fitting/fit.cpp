// The fit's public functions: the solving is done in the fit's module (fitting/module/),
// loaded on first use.
#include "fitting/fit.h"

#include "common/module.h"
#include "fitting/detail/fit_module.h"

#include <algorithm>

namespace phonoscope::fitting {
namespace {

const detail::FitModule& fitModule() { return common::module<detail::FitModule>("fitting"); }

}  // namespace

FitResult fitKeys(const keys::KeySet& keys, const face::MouthModel& model, const FitOptions& options,
                  const std::string& origin) {
  return fitModule().fitKeys(keys, model, options, origin);
}

KeyFit fitKey(const ModelKey& key, const face::MouthModel& model, const FitOptions& options,
              const std::vector<double>& start) {
  return fitModule().fitKey(key, model, options, start);
}

FitSummary summarise(const std::vector<KeyFit>& keys) {
  FitSummary s;
  if (keys.empty()) return s;
  std::vector<double> pct;
  double iterations = 0;
  for (const KeyFit& k : keys) {
    pct.push_back(k.residual_pct);
    iterations += k.iterations;
    if (!k.converged) ++s.unconverged;
    if (s.worst_frame < 0 || k.residual_pct > s.worst_residual_pct)
      s.worst_residual_pct = k.residual_pct, s.worst_frame = k.frame;
  }
  std::sort(pct.begin(), pct.end());
  const size_t n = pct.size();
  s.median_residual_pct = n % 2 ? pct[n / 2] : 0.5 * (pct[n / 2 - 1] + pct[n / 2]);
  s.mean_iterations = iterations / n;
  return s;
}

}  // namespace phonoscope::fitting
