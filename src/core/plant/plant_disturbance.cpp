#include "ppo_tracking/plant/plant_disturbance.hpp"

#include "ppo_tracking/io/config_section.hpp"

namespace ppo_tracking {

DriveTrainParameters disturbedPlant(const DriveTrainParameters& nominal,
                                    const PlantDisturbance& disturbance) {
  DriveTrainParameters p = nominal;
  p.input_inertia *= disturbance.input_inertia_scale;
  p.output_damping *= disturbance.output_damping_scale;
  p.capacity_limit = disturbance.capacity_limit;
  return p;
}

RobustnessStudy loadRobustnessStudy(const std::string& path) {
  ConfigSection study = ConfigSection::fromFile(path, "robustness");
  RobustnessStudy result;
  result.noise_seed = study.seed("noise_seed");
  ConfigSection scenarios = study.section("scenarios");
  for (const std::string& name : scenarios.keys()) {
    ConfigSection s = scenarios.section(name);
    PlantDisturbance d;
    d.name = name;
    if (s.has("input_inertia_scale"))
      d.input_inertia_scale = s.number("input_inertia_scale", Range::positive());
    if (s.has("output_damping_scale"))
      d.output_damping_scale = s.number("output_damping_scale", Range::positive());
    if (s.has("capacity_limit")) {
      const double limit = s.number("capacity_limit", Range::nonNegative());
      if (limit > 0.0) d.capacity_limit = limit;
    }
    if (s.has("measurement_noise"))
      d.measurement_noise = s.number("measurement_noise", Range::nonNegative());
    s.finish();
    result.scenarios.push_back(d);
  }
  scenarios.finish();
  study.finish();
  if (result.scenarios.empty()) study.fail("scenarios", "no scenario defined");
  return result;
}

}  // namespace ppo_tracking
