#include "ppo_tracking/plant/domain_randomisation.hpp"

#include "ppo_tracking/random.hpp"

namespace ppo_tracking {

namespace {

double uniformIn(const Interval& interval, Random& random) {
  return interval.low + (interval.high - interval.low) * random.uniform();
}

}  // namespace

EpisodePlant DomainRandomisation::draw(int run, int episode) const {
  Random random(Random(seed, static_cast<std::uint64_t>(run)).next(),
                static_cast<std::uint64_t>(episode));
  EpisodePlant plant;
  PlantDisturbance& d = plant.disturbance;
  d.name = "randomised";
  d.input_inertia_scale = uniformIn(input_inertia_scale, random);
  d.output_damping_scale = uniformIn(output_damping_scale, random);
  d.measurement_noise = uniformIn(measurement_noise, random);
  const double limit = uniformIn(capacity_limit.value_or(Interval{}), random);
  if (capacity_limit) d.capacity_limit = limit;
  plant.noise_seed = random.next();
  return plant;
}

}  // namespace ppo_tracking
