#include "ppo_tracking/control/controller_set.hpp"

#include "ppo_tracking/control/pi_controller.hpp"
#include "ppo_tracking/control/preview_oracle.hpp"
#include "ppo_tracking/training/policy_controller.hpp"

namespace ppo_tracking {

std::vector<NamedController> makeControllers(const Experiment& experiment,
                                             const std::vector<std::string>& pi_gains_paths,
                                             const std::vector<int>& oracle_horizons,
                                             const std::vector<std::string>& policies) {
  const DriveTrainParameters& plant = experiment.plant().drive_train;
  std::vector<NamedController> controllers;
  for (const std::string& given : pi_gains_paths) {
    // "<experiment>=<path>" uses gains fitted for another experiment on purpose.
    const auto equals = given.find('=');
    const std::string fitted_for =
        equals == std::string::npos ? experiment.name() : given.substr(0, equals);
    const std::string path = equals == std::string::npos ? given : given.substr(equals + 1);
    auto pi = std::make_unique<PiController>(loadPiGains(path, fitted_for), plant.input_torque,
                                             plant.time_step);
    controllers.push_back({pi->name(), std::move(pi)});
  }
  for (const int horizon : oracle_horizons) {
    auto oracle = std::make_unique<PreviewOracle>(plant, experiment.config().lag,
                                                  experiment.config().reward_beta, horizon);
    controllers.push_back({oracle->name(), std::move(oracle)});
  }
  for (const std::string& item : policies) {
    const auto equals = item.find('=');
    const std::string path = equals == std::string::npos ? item : item.substr(equals + 1);
    auto policy = std::make_unique<PolicyController>(loadPolicyController(path));
    const std::string label = equals == std::string::npos ? policy->name() : item.substr(0, equals);
    controllers.push_back({label, std::move(policy)});
  }
  return controllers;
}

}  // namespace ppo_tracking
