#include "exporters/detail/bounded_least_squares.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <vector>

namespace phonoscope::exporters::detail {
namespace {

enum class State { Lower, Upper, Free };

// The minimiser over the free unknowns with the others held at their bounds.
Eigen::VectorXd freeSolution(const Eigen::MatrixXd& G, const Eigen::VectorXd& c, const Eigen::VectorXd& w,
                             const std::vector<int>& free) {
  const int k = int(free.size());
  Eigen::MatrixXd Gff(k, k);
  Eigen::VectorXd rhs(k);
  for (int a = 0; a < k; ++a) {
    rhs[a] = c[free[a]] - G.row(free[a]).dot(w);
    for (int b = 0; b < k; ++b) {
      Gff(a, b) = G(free[a], free[b]);
      rhs[a] += G(free[a], free[b]) * w[free[b]];
    }
  }
  return Gff.ldlt().solve(rhs);
}

// The unknown at a bound whose gradient pushes it inward the most, or -1 (optimal).
int mostViolating(const Eigen::MatrixXd& G, const Eigen::VectorXd& c, const Eigen::VectorXd& w,
                  const std::vector<State>& state, double tolerance) {
  const Eigen::VectorXd gradient = G * w - c;
  int best = -1;
  double worst = tolerance;
  for (int i = 0; i < int(w.size()); ++i) {
    const double push = state[i] == State::Lower ? -gradient[i] : state[i] == State::Upper ? gradient[i] : 0.0;
    if (push > worst) worst = push, best = i;
  }
  return best;
}

}  // namespace

Eigen::VectorXd boundedLeastSquares(const Eigen::MatrixXd& G, const Eigen::VectorXd& c, double lower, double upper,
                                    int* steps) {
  const int n = int(c.size());
  Eigen::VectorXd w = Eigen::VectorXd::Constant(n, lower);
  if (n == 0) return w;
  std::vector<State> state(n, State::Lower);
  const double tolerance = 1e-12 * std::max(1.0, G.diagonal().maxCoeff());
  int solved = 0;
  for (int freed = mostViolating(G, c, w, state, tolerance); freed >= 0 && solved < 20 * n;
       freed = mostViolating(G, c, w, state, tolerance)) {
    state[freed] = State::Free;
    for (;;) {  // solve the free set; cut the step back at the first bound it crosses
      std::vector<int> free;
      for (int i = 0; i < n; ++i)
        if (state[i] == State::Free) free.push_back(i);
      const Eigen::VectorXd z = freeSolution(G, c, w, free);
      ++solved;
      double step = 1.0;
      int blocking = -1;
      for (int a = 0; a < int(free.size()); ++a) {
        const double from = w[free[a]], to = z[a];
        const double bound = to < lower ? lower : to > upper ? upper : to;
        if (bound != to && to != from && (bound - from) / (to - from) < step)
          step = std::max(0.0, (bound - from) / (to - from)), blocking = a;
      }
      for (int a = 0; a < int(free.size()); ++a)
        w[free[a]] = std::clamp(w[free[a]] + step * (z[a] - w[free[a]]), lower, upper);
      if (blocking < 0) break;
      const int i = free[blocking];
      w[i] = z[blocking] < lower ? lower : upper;
      state[i] = z[blocking] < lower ? State::Lower : State::Upper;
    }
  }
  if (steps) *steps = solved;
  return w;
}

}  // namespace phonoscope::exporters::detail
