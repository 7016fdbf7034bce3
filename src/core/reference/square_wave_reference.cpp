#include <algorithm>
#include <stdexcept>

#include "ppo_tracking/reference/reference_classes.hpp"

namespace ppo_tracking {

SquareWaveReference::SquareWaveReference(SplineReference smooth, int min_jumps, int max_jumps,
                                         double amplitude)
    : smooth_(std::move(smooth)),
      min_jumps_(min_jumps),
      max_jumps_(max_jumps),
      amplitude_(amplitude) {
  if (min_jumps_ < 0 || max_jumps_ < min_jumps_)
    throw std::invalid_argument("jump counts must satisfy 0 <= min <= max");
}

double SquareWaveReference::squareWave(int k, int steps, int jumps, double amplitude) {
  // Segment j covers [j K / (n+1), (j+1) K / (n+1)); the last step belongs
  // to the last segment so that exactly n sign changes fall inside.
  const int segment = std::min(k * (jumps + 1) / steps, jumps);
  return segment % 2 == 0 ? amplitude : -amplitude;
}

Reference SquareWaveReference::generate(std::uint64_t seed, std::uint64_t index) const {
  Random random(seed, index);
  const Reference smooth = smooth_.draw(random);
  const int jumps = random.uniformInt(min_jumps_, max_jumps_);
  std::vector<double> values = smooth.values();
  const int steps = smooth.steps();
  if (jumps + 1 > steps) throw std::invalid_argument("more jumps than steps");
  for (int k = 0; k <= steps; ++k) values[k] += squareWave(k, steps, jumps, amplitude_);
  return Reference(std::move(values), smooth.initialInputSpeed());
}

}  // namespace ppo_tracking
