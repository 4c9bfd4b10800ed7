// The fit's module (common/module.h): the Ceres problems of fitting/fit.h.
#include "fitting/detail/fit_module.h"

#include "common/module.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <functional>
#include <stdexcept>

namespace phonoscope::fitting::detail {

namespace {

constexpr int kTensions = 8;  // face::mouthParameters()
using Tensions = std::array<double, kTensions>;
using Eigen::Vector2d;

struct Observation {
  int point;        // model point index
  Vector2d target;  // model plane, mm
};

// What one key asks of the model.
struct KeyData {
  std::vector<Observation> points;
  std::optional<double> width_mm, height_mm;
  std::optional<double> opening_mm;  // the traced inner opening (inner_2 over inner_6), weighted
  double opening_weight = 0;
  int corner_l = -1, corner_r = -1, upper_inner = -1, lower_inner = -1;  // model point indices
  int count() const { return static_cast<int>(points.size()) + bool(width_mm) + bool(height_mm); }
  int residualCount() const {
    return 2 * static_cast<int>(points.size()) + bool(width_mm) + bool(height_mm) + bool(opening_mm);
  }
};

// The key's residuals for tensions t (face::mouthParameters() order): per point the frontal
// error (x, y), then the measure errors. For the solver they are robustified (the square
// root of Huber's rho spread over the two components, so that one residual block serves
// all points) and divided by the square root of the observation count: the key's cost is
// then its mean squared error, and the priors' weights mean the same whatever the points.
class KeyResiduals {
 public:
  KeyResiduals(const face::MouthModel& model, const KeyData& data, double loss_scale_mm)
      : model_(model), data_(data), delta_(loss_scale_mm), scale_(1 / std::sqrt(std::max(1, data.count()))) {
    for (const std::string& name : face::mouthParameters()) {
      const auto& all = model.parameterNames();
      index_.push_back(static_cast<int>(std::find(all.begin(), all.end(), name) - all.begin()));
    }
  }

  int residualCount() const { return data_.residualCount(); }

  template <class T>
  bool evaluate(const T* t, T* residual, bool for_solver) const {
    using V3 = Eigen::Matrix<T, 3, 1>;
    using V2 = Eigen::Matrix<T, 2, 1>;
    std::vector<T> params(model_.parameterCount(), T(0.0));
    for (int i = 0; i < kTensions; ++i) params[index_[i]] = t[i];
    std::vector<V3> control(model_.controlCount()), points(model_.pointNames().size());
    model_.evaluate(params.data(), control.data(), points.data());
    int r = 0;
    for (const Observation& o : data_.points) {
      V2 d = points[o.point].template head<2>() - o.target.cast<T>();
      if (for_solver) {
        // Huber: rho(s) = s for s <= delta^2, else 2 delta sqrt(s) - delta^2.
        T s = d.squaredNorm();
        if (s > T(delta_ * delta_)) {
          using std::sqrt;
          T length = sqrt(s);
          d *= sqrt(T(2.0 * delta_) * length - T(delta_ * delta_)) / length;
        }
      }
      residual[r++] = d.x();
      residual[r++] = d.y();
    }
    if (data_.width_mm)
      residual[r++] = (points[data_.corner_l] - points[data_.corner_r]).template head<2>().norm() - T(*data_.width_mm);
    if (data_.height_mm)
      residual[r++] = points[data_.upper_inner].y() - points[data_.lower_inner].y() - T(*data_.height_mm);
    // The lips' separation is what a lip-reader sees first: its error counts opening_weight
    // times over (the points alone let the cheeks' asymmetry leave a closed mouth ajar).
    if (data_.opening_mm)
      residual[r++] = T(data_.opening_weight) *
                      (points[data_.upper_inner].y() - points[data_.lower_inner].y() - T(*data_.opening_mm));
    if (for_solver)
      for (int k = 0; k < r; ++k) residual[k] *= T(scale_);
    return true;
  }

  template <class T>
  bool operator()(const T* t, T* residual) const {
    return evaluate(t, residual, true);
  }

  // RMS of the point distances and measure errors (mm), without the robust loss.
  double rms(const double* t) const {
    std::vector<double> r(residualCount());
    evaluate(t, r.data(), false);
    const size_t points = data_.points.size();
    double sum = 0;
    for (size_t k = 0; k < points; ++k) sum += r[2 * k] * r[2 * k] + r[2 * k + 1] * r[2 * k + 1];
    const size_t measures = r.size() - bool(data_.opening_mm);  // the weighted repeat is left out
    for (size_t k = 2 * points; k < measures; ++k) sum += r[k] * r[k];
    const int n = data_.count();
    return n ? std::sqrt(sum / n) : 0.0;
  }

 private:
  const face::MouthModel& model_;
  const KeyData& data_;
  double delta_, scale_;
  std::vector<int> index_;
};

// sqrt(weight) (t - target): the prior toward rest (target 0).
class PriorCost : public ceres::SizedCostFunction<kTensions, kTensions> {
 public:
  explicit PriorCost(double weight) : w_(std::sqrt(weight)) {}
  bool Evaluate(double const* const* x, double* residual, double** jacobian) const override {
    for (int i = 0; i < kTensions; ++i) residual[i] = w_ * x[0][i];
    if (jacobian && jacobian[0]) {
      std::fill(jacobian[0], jacobian[0] + kTensions * kTensions, 0.0);
      for (int i = 0; i < kTensions; ++i) jacobian[0][i * kTensions + i] = w_;
    }
    return true;
  }

 private:
  double w_;
};

// sqrt(weight) (a - b): smoothing between neighbouring keys.
class SmoothCost : public ceres::SizedCostFunction<kTensions, kTensions, kTensions> {
 public:
  explicit SmoothCost(double weight) : w_(std::sqrt(weight)) {}
  bool Evaluate(double const* const* x, double* residual, double** jacobian) const override {
    for (int i = 0; i < kTensions; ++i) residual[i] = w_ * (x[0][i] - x[1][i]);
    for (int b = 0; b < 2; ++b) {
      if (!jacobian || !jacobian[b]) continue;
      std::fill(jacobian[b], jacobian[b] + kTensions * kTensions, 0.0);
      for (int i = 0; i < kTensions; ++i) jacobian[b][i * kTensions + i] = b ? -w_ : w_;
    }
    return true;
  }

 private:
  double w_;
};

KeyData keyData(const ModelKey& key, const face::MouthModel& model, const FitOptions& options) {
  KeyData data;
  for (const auto& [name, target] : key.points) {
    const int index = modelPointIndex(model, name);
    if (index >= 0) data.points.push_back({index, target});
  }
  data.width_mm = key.width_mm;
  data.height_mm = key.height_mm;
  data.corner_l = model.pointIndex("corner_l");
  data.corner_r = model.pointIndex("corner_r");
  data.upper_inner = model.pointIndex("upper_inner_mid");
  data.lower_inner = model.pointIndex("lower_inner_mid");
  auto upper = key.points.find("inner_2"), lower = key.points.find("inner_6");
  if (options.opening_weight > 0 && upper != key.points.end() && lower != key.points.end()) {
    data.opening_mm = std::max(0.0, upper->second.y() - lower->second.y());
    data.opening_weight = options.opening_weight;
  }
  return data;
}

// One key's cost functions, kept across the solver's phases (problems do not own them).
struct KeyCost {
  KeyCost(const KeyResiduals& residuals, const FitOptions& options)
      : data(new ceres::AutoDiffCostFunction<KeyResiduals, ceres::DYNAMIC, kTensions>(
            new KeyResiduals(residuals), residuals.residualCount())),
        prior(options.rest_weight > 0 ? new PriorCost(options.rest_weight) : nullptr) {}
  void addTo(ceres::Problem& problem, double* t) const {
    problem.AddResidualBlock(data.get(), nullptr, t);
    if (prior) problem.AddResidualBlock(prior.get(), nullptr, t);
    for (int i = 0; i < kTensions; ++i) {
      problem.SetParameterLowerBound(t, i, 0.0);
      problem.SetParameterUpperBound(t, i, 1.0);
    }
  }
  std::unique_ptr<ceres::CostFunction> data, prior;
};

struct SolveStats {
  bool converged = false;
  int iterations = 0;
  std::string problem;
};

ceres::Problem::Options problemOptions() {
  ceres::Problem::Options o;
  o.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  return o;
}

// Levenberg-Marquardt within the bounds [0, 1], with an active set. Ceres projects a step
// that leaves the box back onto it, which crawls when the optimum lies on a bound; so a
// tension that reaches a bound while the gradient presses it outward is held there and the
// others are solved again, in phases of a few iterations, until the solution converges with
// a consistent set (the Karush-Kuhn-Tucker conditions: every held tension presses outward).
// `held` (per block, tension indices) starts from a guess, such as the previous key's set,
// and ends as the set found.
SolveStats solveWithinBounds(const std::function<void(ceres::Problem&)>& build, const std::vector<double*>& blocks,
                             std::vector<std::vector<int>>& held, const FitOptions& options,
                             ceres::LinearSolverType solver) {
  constexpr int kPhaseIterations = 4;
  constexpr double kAtBound = 1e-4;  // closer than this to a bound counts as on it
  ceres::Solver::Options o;
  o.linear_solver_type = solver;
  o.num_threads = 1;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  held.resize(blocks.size());
  SolveStats stats;
  ceres::Problem::EvaluateOptions evaluate;
  evaluate.parameter_blocks = blocks;
  while (stats.iterations < options.max_iterations) {
    ceres::Problem problem(problemOptions());
    build(problem);
    for (size_t b = 0; b < blocks.size(); ++b) {
      for (int i : held[b]) blocks[b][i] = blocks[b][i] < 0.5 ? 0.0 : 1.0;  // a held tension sits on its bound
      if (held[b].size() == kTensions) problem.SetParameterBlockConstant(blocks[b]);
      else if (!held[b].empty()) problem.SetManifold(blocks[b], new ceres::SubsetManifold(kTensions, held[b]));
    }
    o.max_num_iterations = std::min(kPhaseIterations, options.max_iterations - stats.iterations);
    ceres::Solver::Summary summary;
    ceres::Solve(o, &problem, &summary);
    stats.iterations += std::max(1, static_cast<int>(summary.iterations.size()) - 1);
    if (summary.termination_type == ceres::FAILURE || summary.termination_type == ceres::USER_FAILURE) {
      stats.problem = "solver failed: " + summary.message;
      return stats;
    }
    // The gradient with every tension free tells which bounds press outward.
    ceres::Problem free(problemOptions());
    build(free);
    double cost = 0;
    std::vector<double> gradient;
    free.Evaluate(evaluate, &cost, nullptr, &gradient, nullptr);
    bool changed = false;
    for (size_t b = 0; b < blocks.size(); ++b) {
      std::vector<int> pressing;
      for (int i = 0; i < kTensions; ++i) {
        const double t = blocks[b][i], g = gradient[b * kTensions + i];
        if ((t <= kAtBound && g > 0) || (t >= 1 - kAtBound && g < 0)) pressing.push_back(i);
      }
      changed |= pressing != held[b];
      held[b] = std::move(pressing);
    }
    if (summary.termination_type == ceres::CONVERGENCE && !changed) {
      stats.converged = true;
      return stats;
    }
  }
  stats.problem = "no convergence in " + std::to_string(options.max_iterations) + " iterations";
  return stats;
}

void record(KeyFit& fit, const SolveStats& stats) {
  fit.converged = stats.converged;
  fit.iterations = stats.iterations;
  fit.problem = stats.problem;
}

SolveStats solveKey(const KeyCost& cost, Tensions& t, std::vector<int>& held, const FitOptions& options) {
  std::vector<std::vector<int>> sets = {held};
  SolveStats stats = solveWithinBounds([&](ceres::Problem& p) { cost.addTo(p, t.data()); }, {t.data()}, sets,
                                       options, ceres::DENSE_QR);
  held = sets[0];
  return stats;
}

void finish(KeyFit& fit, const Tensions& t, const KeyResiduals& residuals, const face::MouthModel& model) {
  for (int i = 0; i < kTensions; ++i) fit.tensions[face::mouthParameters()[i]] = t[i];
  fit.residual_mm = residuals.rms(t.data());
  fit.residual_pct = 100 * fit.residual_mm / model.restWidth();
}

Tensions startingPoint(const std::vector<double>& start) {
  Tensions t{};
  for (size_t i = 0; i < start.size() && i < t.size(); ++i) t[i] = std::clamp(start[i], 0.0, 1.0);
  return t;
}

void requireMouthParameters(const face::MouthModel& model) {
  const auto& all = model.parameterNames();
  for (const std::string& name : face::mouthParameters())
    if (std::find(all.begin(), all.end(), name) == all.end())
      throw std::runtime_error("the rig has no mouth parameter \"" + name + "\" (SPEC 2.1)");
}

KeyFit solveKeyAlone(const ModelKey& key, const face::MouthModel& model, const FitOptions& options,
                     const std::vector<double>& start) {
  requireMouthParameters(model);
  KeyData data = keyData(key, model, options);
  KeyResiduals residuals(model, data, options.loss_scale_mm);
  KeyCost cost(residuals, options);
  Tensions t = startingPoint(start);
  std::vector<int> held;
  KeyFit fit;
  fit.frame = key.frame;
  fit.time_s = key.time_s;
  record(fit, solveKey(cost, t, held, options));
  finish(fit, t, residuals, model);
  return fit;
}

// Every key's observations, refused when a key has too few.
std::vector<KeyData> keysData(const ModelSpace& space, const face::MouthModel& model, const FitOptions& options,
                              const std::string& origin) {
  std::vector<KeyData> data;
  for (size_t i = 0; i < space.keys.size(); ++i) {
    data.push_back(keyData(space.keys[i], model, options));
    const KeyData& d = data.back();
    if (static_cast<int>(d.points.size()) < options.min_points && !d.width_mm && !d.height_mm)
      throw std::runtime_error(origin + ": key " + std::to_string(i) + " (frame " +
                               std::to_string(space.keys[i].frame) + "): " + std::to_string(d.points.size()) +
                               " mouth point(s); the fit needs at least " + std::to_string(options.min_points) +
                               ", or a width or height");
  }
  return data;
}

FitResult solveKeys(const keys::KeySet& keys, const face::MouthModel& model, const FitOptions& options,
                    const std::string& origin) {
  keys::validateKeys(keys, origin);
  try {
    requireMouthParameters(model);
  } catch (const std::exception& e) {
    throw std::runtime_error(origin + ": " + e.what());
  }
  const ModelSpace space = toModelSpace(keys, model, options.space, origin);
  const std::vector<KeyData> data = keysData(space, model, options, origin);
  FitResult result;
  result.mapping = space.mapping;
  result.neutral_frame = space.neutral_frame;
  std::vector<KeyResiduals> residuals;
  std::vector<KeyCost> costs;
  for (const KeyData& d : data) residuals.emplace_back(model, d, options.loss_scale_mm);
  for (const KeyResiduals& r : residuals) costs.emplace_back(r, options);
  // Independent fits, each warm started from the previous key: its tensions and the
  // tensions it held on their bounds.
  std::vector<Tensions> t(space.keys.size());
  std::vector<std::vector<int>> held(t.size());
  for (size_t i = 0; i < t.size(); ++i) {
    t[i] = i ? t[i - 1] : Tensions{};
    if (i) held[i] = held[i - 1];
    KeyFit fit;
    fit.frame = space.keys[i].frame;
    fit.time_s = space.keys[i].time_s;
    record(fit, solveKey(costs[i], t[i], held[i], options));
    result.keys.push_back(fit);
  }
  // Smoothing: all keys together, neighbours tied by the smoothing weight.
  if (options.smooth_weight > 0 && t.size() > 1) {
    SmoothCost smooth(options.smooth_weight);
    std::vector<double*> blocks;
    for (Tensions& ti : t) blocks.push_back(ti.data());
    auto build = [&](ceres::Problem& p) {
      for (size_t i = 0; i < t.size(); ++i) costs[i].addTo(p, blocks[i]);
      for (size_t i = 1; i < t.size(); ++i) p.AddResidualBlock(&smooth, nullptr, blocks[i - 1], blocks[i]);
    };
    SolveStats joint = solveWithinBounds(build, blocks, held, options, ceres::SPARSE_NORMAL_CHOLESKY);
    for (KeyFit& fit : result.keys) record(fit, joint);
  }
  for (size_t i = 0; i < t.size(); ++i) finish(result.keys[i], t[i], residuals[i], model);
  result.summary = summarise(result.keys);
  return result;
}

const FitModule kModule{solveKeys, solveKeyAlone};

}  // namespace
}  // namespace phonoscope::fitting::detail

PHONOSCOPE_MODULE(fitting, phonoscope::fitting::detail::kModule)
