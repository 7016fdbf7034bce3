#pragma once

#include <ros/node_handle.h>
#include <ros/service_server.h>

#include <optional>

#include "ppo_tracking/SetPiGains.h"
#include "ppo_tracking/control/pi_controller.hpp"
#include "ppo_tracking/experiment.hpp"
#include "ppo_tracking/nodes/controller_loop.hpp"

namespace ppo_tracking::nodes {

// PI control in the loop: the core PiController with the gains fit_pi_gains
// wrote to ~gains_file (fitted by the node itself when the file is missing
// and ~fit_if_missing is set). ~set_pi_gains replaces the gains from the
// next episode on; every new episode starts with a reset integrator.
class PiControllerNode {
 public:
  PiControllerNode(ros::NodeHandle& handle, ros::NodeHandle& private_handle);

 private:
  PiControllerNode(ros::NodeHandle& handle, ros::NodeHandle& private_handle,
                   const ParameterReader& parameters, const Experiment& experiment);

  Controller& controllerForEpisode();
  bool setGains(SetPiGains::Request& request, SetPiGains::Response& response);

  DriveTrainParameters plant_;
  ControllerLoop loop_;  // before the gains: topics are advertised while a fit runs
  PiGains gains_;        // the gains of the next episode
  std::optional<PiController> controller_;
  ros::ServiceServer set_gains_;
};

}  // namespace ppo_tracking::nodes
