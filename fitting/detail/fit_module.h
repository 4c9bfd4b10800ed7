// Internal to the fitting library (fitting/detail/): the table of the fit's module
// (common/module.h), phonoscope-fitting.so, which holds the Ceres problems so that only
// the commands that fit load Ceres and its solvers.
#pragma once

#include "fitting/fit.h"

#include <string>
#include <vector>

namespace phonoscope::fitting::detail {

struct FitModule {
  FitResult (*fitKeys)(const keys::KeySet& keys, const face::MouthModel& model, const FitOptions& options,
                       const std::string& origin);
  KeyFit (*fitKey)(const ModelKey& key, const face::MouthModel& model, const FitOptions& options,
                   const std::vector<double>& start);
};

}  // namespace phonoscope::fitting::detail
