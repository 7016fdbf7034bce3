#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "ppo_tracking/plant/drive_train.hpp"

namespace ppo_tracking {

// A departure of the simulated plant from the nominal model the controllers
// were designed or trained for (the paper's future work): mismatched
// parameters, a torque limit and measurement noise on the speeds the
// controllers see. The reward is always computed on the true state.
struct PlantDisturbance {
  std::string name = "nominal";
  double input_inertia_scale = 1.0;                                 // true J_in = scale * nominal
  double output_damping_scale = 1.0;                                // true eta = scale * nominal
  double capacity_limit = std::numeric_limits<double>::infinity();  // Nm
  double measurement_noise = 0.0;  // std of Gaussian noise on w_in, w_out, rad/s
};

// The true plant under a disturbance.
DriveTrainParameters disturbedPlant(const DriveTrainParameters& nominal,
                                    const PlantDisturbance& disturbance);

struct RobustnessStudy {
  std::uint64_t noise_seed = 0;
  std::vector<PlantDisturbance> scenarios;
};

// config/robustness.yaml: a noise seed and named scenarios; omitted fields of
// a scenario keep their nominal value, a capacity_limit of 0 means none.
RobustnessStudy loadRobustnessStudy(const std::string& path);

}  // namespace ppo_tracking
