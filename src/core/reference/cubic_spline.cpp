#include "ppo_tracking/reference/cubic_spline.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ppo_tracking {

UniformCubicSpline::UniformCubicSpline(std::vector<double> knot_values, double span)
    : y_(std::move(knot_values)) {
  const int n = static_cast<int>(y_.size());
  if (n < 4) throw std::invalid_argument("a not-a-knot cubic spline needs at least 4 knots");
  if (!(span > 0.0)) throw std::invalid_argument("spline span must be > 0");
  h_ = span / (n - 1);

  // Unknowns: second derivatives M_0 .. M_n-1. Interior rows are the usual
  // continuity of the first derivative; the first and last rows make the
  // third derivative continuous at the second and second-to-last knots.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
  a(0, 0) = 1.0;
  a(0, 1) = -2.0;
  a(0, 2) = 1.0;
  a(n - 1, n - 3) = 1.0;
  a(n - 1, n - 2) = -2.0;
  a(n - 1, n - 1) = 1.0;
  for (int i = 1; i < n - 1; ++i) {
    a(i, i - 1) = 1.0;
    a(i, i) = 4.0;
    a(i, i + 1) = 1.0;
    b(i) = 6.0 / (h_ * h_) * (y_[i - 1] - 2.0 * y_[i] + y_[i + 1]);
  }
  const Eigen::VectorXd m = a.fullPivLu().solve(b);
  second_derivative_.assign(m.data(), m.data() + n);
}

double UniformCubicSpline::operator()(double x) const {
  const int n = static_cast<int>(y_.size());
  const int i = std::clamp(static_cast<int>(std::floor(x / h_)), 0, n - 2);
  const double left = x - i * h_;
  const double right = (i + 1) * h_ - x;
  const double m0 = second_derivative_[i];
  const double m1 = second_derivative_[i + 1];
  return m0 * right * right * right / (6.0 * h_) + m1 * left * left * left / (6.0 * h_) +
         (y_[i] / h_ - m0 * h_ / 6.0) * right + (y_[i + 1] / h_ - m1 * h_ / 6.0) * left;
}

}  // namespace ppo_tracking
