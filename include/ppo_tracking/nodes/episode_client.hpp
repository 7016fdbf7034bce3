#pragma once

#include <ros/callback_queue.h>
#include <ros/node_handle.h>
#include <ros/service_client.h>
#include <ros/spinner.h>
#include <ros/subscriber.h>

#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "ppo_tracking/ClutchTorque.h"
#include "ppo_tracking/ShaftSpeeds.h"
#include "ppo_tracking/Transition.h"

namespace ppo_tracking::nodes {

class EpisodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct EpisodeSpec {
  std::string experiment;  // empty: the nodes' ~experiment
  std::string reference_set;
  std::uint32_t reference_index = 0;
  std::uint32_t episode = 0;
};

struct PlayedEpisode {
  std::vector<double> rewards;          // r_0 .. r_K-1 as the plant reported them
  std::string controller;               // the name on the episode's ClutchTorque messages
  std::vector<Transition> transitions;  // steps 0 .. K-1, when the client collects them
};

// The sum of the rewards in step order, as the headless runner sums them.
double episodicReward(const PlayedEpisode& episode);

// Plays episodes through the graph: resets the reference node, then the
// plant (services reference/reset_episode and plant/reset_episode), and
// collects the rewards the plant publishes until the episode ends; with
// `collect_transitions` also the Transition of every step (the PPO policy
// node publishes them on `transitions`). Runs its own callback thread, so
// play() may block the caller's.
class EpisodeClient {
 public:
  EpisodeClient(const ros::NodeHandle& handle, ros::WallDuration episode_timeout,
                bool collect_transitions = false);

  // Connects to the reset services, before the first play(); throws
  // std::runtime_error when one is not there within the timeout.
  void waitForServices(ros::WallDuration timeout);
  // Throws EpisodeError when a reset is refused or the episode (with its
  // transitions) does not end within the episode timeout.
  PlayedEpisode play(const EpisodeSpec& spec);
  // Ends the play() under way and every later one with EpisodeError, from
  // any thread (a nodelet's destructor stops its driver's thread so).
  void stop();

 private:
  void reset(ros::ServiceClient& service, const EpisodeSpec& spec);
  void onSpeeds(const ShaftSpeeds::ConstPtr& speeds);
  void onTorque(const ClutchTorque::ConstPtr& torque);
  void onTransition(const Transition::ConstPtr& transition);
  bool complete() const;  // ended, a torque seen, and every transition in

  ros::CallbackQueue queue_;
  ros::NodeHandle handle_;
  ros::WallDuration episode_timeout_;
  bool collect_transitions_;
  ros::ServiceClient reference_reset_;
  ros::ServiceClient plant_reset_;
  ros::Subscriber speeds_;
  ros::Subscriber torque_;
  ros::Subscriber transition_;

  std::mutex mutex_;  // guards the episode below, written by the callback thread
  std::condition_variable episode_ended_;
  std::uint32_t episode_ = 0;
  std::vector<double> rewards_;  // index k - 1: r_k-1, from the ShaftSpeeds of step k
  std::vector<bool> received_;
  std::string controller_;
  std::map<std::uint32_t, Transition> transitions_;  // by step
  bool ended_ = false;
  bool stopped_ = false;

  ros::AsyncSpinner spinner_;  // last: stops before the members it serves go
};

}  // namespace ppo_tracking::nodes
