#pragma once

#include <cstdint>
#include <optional>

#include "ppo_tracking/plant/plant_disturbance.hpp"

namespace ppo_tracking {

struct Interval {
  double low = 0.0;
  double high = 0.0;
};

// The plant a training episode is played on, and the seed of its measurement
// noise.
struct EpisodePlant {
  PlantDisturbance disturbance;
  std::uint64_t noise_seed = 0;
};

// Robust training: every training episode draws its plant uniformly from
// these ranges (evaluation and test stay on the nominal plant). Omitted
// ranges keep the nominal value; no capacity range means no limit.
struct DomainRandomisation {
  std::uint64_t seed = 0;
  Interval input_inertia_scale{1.0, 1.0};
  Interval output_damping_scale{1.0, 1.0};
  Interval measurement_noise{0.0, 0.0};    // std, rad/s
  std::optional<Interval> capacity_limit;  // Nm

  // Episode `episode` of run `run`: a function of (seed, run, episode) only,
  // so a resumed run draws the same plants.
  EpisodePlant draw(int run, int episode) const;
};

}  // namespace ppo_tracking
