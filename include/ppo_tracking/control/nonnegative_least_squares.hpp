#pragma once

#include <Eigen/Dense>

namespace ppo_tracking {

// min ||A x - b||^2 subject to x >= 0, by Lawson and Hanson's active-set
// method (exact after finitely many steps; meant for the small problems of
// the preview oracle).
Eigen::VectorXd solveNonnegativeLeastSquares(const Eigen::MatrixXd& a, const Eigen::VectorXd& b);

}  // namespace ppo_tracking
