#include <stdexcept>

#include "ppo_tracking/reference/cubic_spline.hpp"
#include "ppo_tracking/reference/reference_classes.hpp"

namespace ppo_tracking {

SplineReference::SplineReference(std::string name, int steps, int knots, double knot_amplitude,
                                 std::vector<double> offsets)
    : name_(std::move(name)),
      steps_(steps),
      knots_(knots),
      knot_amplitude_(knot_amplitude),
      offsets_(std::move(offsets)) {
  if (steps_ < 1) throw std::invalid_argument("reference steps must be >= 1");
  if (knots_ < 4) throw std::invalid_argument("reference knots must be >= 4");
  if (offsets_.empty()) throw std::invalid_argument("reference offsets must not be empty");
}

Reference SplineReference::generate(std::uint64_t seed, std::uint64_t index) const {
  Random random(seed, index);
  return draw(random);
}

Reference SplineReference::draw(Random& random) const {
  const int last = static_cast<int>(offsets_.size()) - 1;
  const double offset = offsets_[last == 0 ? 0 : random.uniformInt(0, last)];
  std::vector<double> knot_values(knots_);
  for (double& value : knot_values) value = offset + knot_amplitude_ * random.uniform();
  const UniformCubicSpline spline(std::move(knot_values), steps_);
  std::vector<double> values(steps_ + 1);
  for (int k = 0; k <= steps_; ++k) values[k] = spline(k);
  return Reference(std::move(values), offset);
}

}  // namespace ppo_tracking
