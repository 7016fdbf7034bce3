#pragma once

#include <Eigen/Dense>

namespace ppo_tracking {

// min ||A x - b||^2 subject to x >= 0, by Lawson and Hanson's active-set
// method (exact after finitely many steps; meant for the small problems of
// the preview oracle). Each of its two loops is capped at `max_iterations`
// (<= 0: 3 n + 10 for n unknowns); reaching a cap throws std::runtime_error
// naming it, rather than returning an unfinished x.
Eigen::VectorXd solveNonnegativeLeastSquares(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                                             int max_iterations = 0);

}  // namespace ppo_tracking
