#include "ppo_tracking/control/nonnegative_least_squares.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace ppo_tracking {

namespace {

// Least squares restricted to the passive set; other entries are zero.
Eigen::VectorXd solvePassive(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                             const Eigen::Array<bool, Eigen::Dynamic, 1>& passive) {
  const int n = static_cast<int>(a.cols());
  Eigen::MatrixXd columns(a.rows(), passive.count());
  for (int j = 0, c = 0; j < n; ++j)
    if (passive(j)) columns.col(c++) = a.col(j);
  const Eigen::VectorXd z = columns.colPivHouseholderQr().solve(b);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  for (int j = 0, c = 0; j < n; ++j)
    if (passive(j)) x(j) = z(c++);
  return x;
}

[[noreturn]] void failAtCap(const char* loop, int cap, Eigen::Index rows, Eigen::Index columns) {
  throw std::runtime_error("non-negative least squares (" + std::to_string(rows) + " x " +
                           std::to_string(columns) + "): no solution within " +
                           std::to_string(cap) + " " + loop + " iterations");
}

}  // namespace

Eigen::VectorXd solveNonnegativeLeastSquares(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                                             int max_iterations) {
  const int n = static_cast<int>(a.cols());
  const int cap = max_iterations > 0 ? max_iterations : 3 * n + 10;
  const double tolerance = 1e-12 * (1.0 + a.norm() * b.norm());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  Eigen::Array<bool, Eigen::Dynamic, 1> passive =
      Eigen::Array<bool, Eigen::Dynamic, 1>::Constant(n, false);
  for (int outer = 0;; ++outer) {
    const Eigen::VectorXd w = a.transpose() * (b - a * x);
    int best = -1;
    for (int j = 0; j < n; ++j)
      if (!passive(j) && w(j) > tolerance && (best < 0 || w(j) > w(best))) best = j;
    if (best < 0) return x;  // the Karush-Kuhn-Tucker conditions hold
    if (outer == cap) failAtCap("outer", cap, a.rows(), n);
    passive(best) = true;
    for (int inner = 0;; ++inner) {
      if (inner == cap) failAtCap("inner", cap, a.rows(), n);
      const Eigen::VectorXd z = solvePassive(a, b, passive);
      bool feasible = true;
      for (int j = 0; j < n; ++j) feasible = feasible && (!passive(j) || z(j) > 0.0);
      if (feasible) {
        x = z;
        break;
      }
      // Step from x toward z until the first passive entry hits zero.
      double alpha = std::numeric_limits<double>::infinity();
      for (int j = 0; j < n; ++j)
        if (passive(j) && z(j) <= 0.0) alpha = std::min(alpha, x(j) / (x(j) - z(j)));
      x += alpha * (z - x);
      for (int j = 0; j < n; ++j)
        if (passive(j) && x(j) <= tolerance) {
          passive(j) = false;
          x(j) = 0.0;
        }
    }
  }
}

}  // namespace ppo_tracking
