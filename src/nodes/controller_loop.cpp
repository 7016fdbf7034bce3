#include "ppo_tracking/ros/controller_loop.hpp"

#include <ros/console.h>
#include <ros/transport_hints.h>

#include "ppo_tracking/ClutchTorque.h"
#include "ppo_tracking/ros/peer_connections.hpp"

namespace ppo_tracking::nodes {

ControllerLoop::ControllerLoop(ros::NodeHandle& handle, ros::NodeHandle& private_handle,
                               const ParameterReader& parameters, int horizon,
                               ControllerForEpisode controller_for_episode)
    : statistics_(private_handle),
      input_timeout_(parameters.seconds("input_timeout", 1.0)),
      peer_timeout_(parameters.seconds("peer_timeout", 30.0)),
      expected_subscribers_(parameters.integer("expected_subscribers", 1, 100, 1)),
      pairing_(horizon, input_timeout_, statistics_,
               [this](const ShaftSpeeds& speeds, const ReferenceHorizon& reference) {
                 act(speeds, reference);
               }),
      controller_for_episode_(std::move(controller_for_episode)),
      torque_(handle.advertise<ClutchTorque>("clutch_torque", 100)) {
  const ros::TransportHints lock_step = ros::TransportHints().tcpNoDelay();
  speeds_ = handle.subscribe<ShaftSpeeds>(
      "shaft_speeds", 100,
      [this](const ShaftSpeeds::ConstPtr& speeds) {
        pairing_.addSpeeds(*speeds, ros::WallTime::now());
      },
      ros::VoidConstPtr(), lock_step);
  horizon_ = handle.subscribe<ReferenceHorizon>(
      "reference_horizon", 100,
      [this](const ReferenceHorizon::ConstPtr& reference) {
        pairing_.addHorizon(*reference, ros::WallTime::now());
      },
      ros::VoidConstPtr(), lock_step);
  expiry_ = handle.createWallTimer(input_timeout_ * 0.25, [this](const ros::WallTimerEvent&) {
    pairing_.dropExpired(ros::WallTime::now());
  });
}

void ControllerLoop::act(const ShaftSpeeds& speeds, const ReferenceHorizon& reference) {
  if (controller_ == nullptr || speeds.episode != episode_) {
    controller_ = &controller_for_episode_();
    controller_->reset();
    episode_ = speeds.episode;
  }
  const DriveTrainState<double> state{speeds.w_in, speeds.w_out, speeds.lagged_torque};
  const Horizon horizon{reference.values.data(), static_cast<int>(reference.values.size())};
  ClutchTorque torque;
  torque.header = speeds.header;
  torque.episode = speeds.episode;
  torque.step = speeds.step;
  torque.capacity_torque = controller_->capacityTorque(state, horizon);
  torque.exploring = false;
  torque.sampled_action = torque.capacity_torque;
  torque.log_probability = 0.0;
  torque.policy_version = 0;
  torque.controller = controller_->name();
  if (!waitForSubscribers(torque_, expected_subscribers_, peer_timeout_))
    ROS_WARN("publishing ClutchTorque although %s",
             describeSubscribers(torque_, expected_subscribers_).c_str());
  torque_.publish(torque);
  statistics_.stepped();
}

}  // namespace ppo_tracking::nodes
