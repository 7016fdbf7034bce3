#include "ppo_tracking/nodes/pi_controller.hpp"

#include <ros/console.h>

#include <cmath>
#include <filesystem>

#include "ppo_tracking/control/pi_gain_fit.hpp"
#include "ppo_tracking/nodes/experiment_library.hpp"

namespace ppo_tracking::nodes {

namespace {

PiGains loadOrFitGains(const ParameterReader& parameters, const Experiment& experiment) {
  const std::string path = parameters.text("gains_file");
  if (!std::filesystem::exists(path)) {
    if (!parameters.boolean("fit_if_missing", false))
      parameters.fail("gains_file", "no file " + path +
                                        "; create it with `rosrun ppo_tracking fit_pi_gains "
                                        "--experiment " +
                                        experiment.name() + " --output " + path +
                                        "` or set ~fit_if_missing");
    ROS_INFO("no PI gains file %s: fitting the gains on the %d training references of %s",
             path.c_str(), experiment.config().training_references, experiment.name().c_str());
    const PiFitResult fit =
        PiGainFit(experiment, loadPiFitConfig(parameters.configDir() + "/pi_fit.yaml")).fit();
    writePiGains(path, experiment.name(), fit.gains, fit.cost);
    ROS_INFO("wrote %s", path.c_str());
  }
  try {
    return loadPiGains(path, experiment.name());
  } catch (const std::exception& e) {
    parameters.fail("gains_file", e.what());
  }
}

}  // namespace

PiControllerNode::PiControllerNode(ros::NodeHandle& handle, ros::NodeHandle& private_handle)
    : PiControllerNode(handle, private_handle, ParameterReader(private_handle),
                       loadExperimentParameter(ParameterReader(private_handle))) {}

PiControllerNode::PiControllerNode(ros::NodeHandle& handle, ros::NodeHandle& private_handle,
                                   const ParameterReader& parameters, const Experiment& experiment)
    : plant_(experiment.plant().drive_train),
      loop_(handle, private_handle, parameters, /*horizon=*/0,
            [this]() -> Controller* { return &controllerForEpisode(); }),
      gains_(loadOrFitGains(parameters, experiment)),
      set_gains_(
          private_handle.advertiseService("set_pi_gains", &PiControllerNode::setGains, this)) {
  ROS_INFO("PI gains K_P = %.6g, K_I = %.6g", gains_.proportional, gains_.integral);
}

Controller& PiControllerNode::controllerForEpisode() {
  controller_.emplace(gains_, plant_.input_torque, plant_.time_step);
  return *controller_;
}

bool PiControllerNode::setGains(SetPiGains::Request& request, SetPiGains::Response& response) {
  InputStatistics& statistics = loop_.statistics();
  statistics.received();
  const bool valid = std::isfinite(request.proportional) && std::isfinite(request.integral) &&
                     std::abs(request.proportional) <= kMaxPiGain &&
                     std::abs(request.integral) <= kMaxPiGain;
  const std::string gains = "K_P = " + std::to_string(request.proportional) +
                            ", K_I = " + std::to_string(request.integral);
  if (!valid) {
    statistics.reject("invalid gains", "SetPiGains",
                      gains + ": both must be finite, within +-" + std::to_string(kMaxPiGain));
    response.ok = false;
    response.message =
        "invalid gains " + gains + ": both must be finite, within +-" + std::to_string(kMaxPiGain);
    return true;
  }
  gains_ = {request.proportional, request.integral};
  response.ok = true;
  response.message = "gains " + gains + " apply from the next episode on";
  ROS_INFO("%s", response.message.c_str());
  return true;
}

}  // namespace ppo_tracking::nodes
