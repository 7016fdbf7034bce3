#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace ppo_tracking {

// Central finite differences of f at x, one coordinate at a time.
template <typename Function>
Eigen::VectorXd centralDifferences(Function f, Eigen::VectorXd x, double step = 1e-6) {
  Eigen::VectorXd gradient(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double saved = x[i];
    x[i] = saved + step;
    const double plus = f(x);
    x[i] = saved - step;
    const double minus = f(x);
    x[i] = saved;
    gradient[i] = (plus - minus) / (2 * step);
  }
  return gradient;
}

inline double relativeError(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).norm() / std::max(1e-12, std::max(a.norm(), b.norm()));
}

}  // namespace ppo_tracking
