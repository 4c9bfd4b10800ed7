// Internal to the blendshape solvers: least squares with every unknown bounded, for the
// small dense problems of a blendshape fit (tens of unknowns).
#pragma once

#include <Eigen/Core>

namespace phonoscope::exporters::detail {

// The w in [lower, upper] (every component) that minimises 1/2 w'Gw - c'w, G symmetric
// positive definite: the bounded least squares min |Aw - d|^2 with G = A'A, c = A'd. An
// active-set method (Lawson & Hanson's, with upper bounds as Stark & Parker's BVLS): the
// free unknowns solved exactly, a step cut back at the first bound it crosses, the
// unknown whose bound the gradient most pushes against freed next; exact after finitely
// many steps. `steps` receives how many subproblems were solved.
Eigen::VectorXd boundedLeastSquares(const Eigen::MatrixXd& G, const Eigen::VectorXd& c, double lower, double upper,
                                    int* steps = nullptr);

}  // namespace phonoscope::exporters::detail
