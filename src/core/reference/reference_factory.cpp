#include <stdexcept>

#include "ppo_tracking/reference/reference_classes.hpp"

namespace ppo_tracking {

std::unique_ptr<ReferenceClass> makeReferenceClass(const ReferenceConfig& config,
                                                   double time_step) {
  const auto spline = [&config] {
    return SplineReference(config.class_name, config.steps, config.knots, config.knot_amplitude,
                           config.offsets);
  };
  if (config.class_name == "smooth" || config.class_name == "offsets")
    return std::make_unique<SplineReference>(spline());
  if (config.class_name == "discontinuities")
    return std::make_unique<SquareWaveReference>(spline(), config.min_jumps, config.max_jumps,
                                                 config.jump_amplitude);
  if (config.class_name == "csv")
    return std::make_unique<CsvReference>(config.csv_path, time_step, config.csv_columns);
  throw std::invalid_argument("unknown reference class '" + config.class_name +
                              "' (smooth, offsets, discontinuities, csv)");
}

}  // namespace ppo_tracking
