#pragma once

#include <ros/node_handle.h>
#include <ros/publisher.h>
#include <ros/subscriber.h>
#include <ros/wall_timer.h>

#include <cstdint>
#include <functional>

#include "ppo_tracking/controller.hpp"
#include "ppo_tracking/ros/controller_input_pairing.hpp"
#include "ppo_tracking/ros/input_statistics.hpp"
#include "ppo_tracking/ros/parameter_reader.hpp"

namespace ppo_tracking::nodes {

// What every controller node shares: subscribes to shaft_speeds and
// reference_horizon, pairs them by step, asks the core controller for T_cap
// and publishes the ClutchTorque of that step. On the first step of a new
// episode it takes the controller `controller_for_episode` returns and
// resets it. Reads ~input_timeout, ~peer_timeout and ~expected_subscribers
// (of clutch_torque: the plant, and the episode driver when there is one).
class ControllerLoop {
 public:
  using ControllerForEpisode = std::function<Controller&()>;

  // `horizon` is the controller's N; horizons must hold N + 1 values.
  ControllerLoop(ros::NodeHandle& handle, ros::NodeHandle& private_handle,
                 const ParameterReader& parameters, int horizon,
                 ControllerForEpisode controller_for_episode);

  InputStatistics& statistics() { return statistics_; }

 private:
  void act(const ShaftSpeeds& speeds, const ReferenceHorizon& horizon);

  InputStatistics statistics_;
  ros::WallDuration input_timeout_;
  ros::WallDuration peer_timeout_;
  std::uint32_t expected_subscribers_;
  ControllerInputPairing pairing_;
  ControllerForEpisode controller_for_episode_;
  Controller* controller_ = nullptr;
  std::uint32_t episode_ = 0;
  ros::Publisher torque_;
  ros::Subscriber speeds_;
  ros::Subscriber horizon_;
  ros::WallTimer expiry_;
};

}  // namespace ppo_tracking::nodes
