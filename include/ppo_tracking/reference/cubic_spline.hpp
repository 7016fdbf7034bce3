#pragma once

#include <vector>

namespace ppo_tracking {

// Interpolating cubic spline with not-a-knot end conditions through knots
// equally spaced on [0, span], the spline scipy's interp1d(kind='cubic')
// builds (the authors' prototype draws its references with it).
class UniformCubicSpline {
 public:
  UniformCubicSpline(std::vector<double> knot_values, double span);

  double operator()(double x) const;

 private:
  std::vector<double> y_;
  std::vector<double> second_derivative_;
  double h_;
};

}  // namespace ppo_tracking
