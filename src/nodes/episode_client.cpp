#include "ppo_tracking/nodes/episode_client.hpp"

#include <ros/init.h>
#include <ros/service.h>
#include <ros/transport_hints.h>

#include <algorithm>
#include <chrono>
#include <numeric>

#include "ppo_tracking/ResetEpisode.h"
#include "ppo_tracking/nodes/peer_connections.hpp"

namespace ppo_tracking::nodes {

double episodicReward(const PlayedEpisode& episode) {
  return std::accumulate(episode.rewards.begin(), episode.rewards.end(), 0.0);
}

EpisodeClient::EpisodeClient(const ros::NodeHandle& handle, ros::WallDuration episode_timeout,
                             bool collect_transitions)
    : handle_(handle),
      episode_timeout_(episode_timeout),
      collect_transitions_(collect_transitions),
      spinner_(1, &queue_) {
  handle_.setCallbackQueue(&queue_);
  speeds_ = handle_.subscribe("shaft_speeds", 1000, &EpisodeClient::onSpeeds, this,
                              ros::TransportHints().tcpNoDelay());
  torque_ = handle_.subscribe("clutch_torque", 1000, &EpisodeClient::onTorque, this,
                              ros::TransportHints().tcpNoDelay());
  if (collect_transitions_)
    transition_ = handle_.subscribe("transitions", 1000, &EpisodeClient::onTransition, this,
                                    ros::TransportHints().tcpNoDelay());
  spinner_.start();
}

void EpisodeClient::waitForServices(ros::WallDuration timeout) {
  reference_reset_ = connectService<ResetEpisode>(handle_, "reference/reset_episode", timeout);
  plant_reset_ = connectService<ResetEpisode>(handle_, "plant/reset_episode", timeout);
}

void EpisodeClient::reset(ros::ServiceClient& service, const EpisodeSpec& spec) {
  ResetEpisode reset;
  reset.request.experiment = spec.experiment;
  reset.request.reference_set = spec.reference_set;
  reset.request.reference_index = spec.reference_index;
  reset.request.episode = spec.episode;
  if (!service.call(reset)) throw EpisodeError("call of " + service.getService() + " failed");
  if (!reset.response.ok)
    throw EpisodeError(service.getService() + " refused episode " + std::to_string(spec.episode) +
                       ": " + reset.response.message);
}

void EpisodeClient::stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  stopped_ = true;
  episode_ended_.notify_one();
}

PlayedEpisode EpisodeClient::play(const EpisodeSpec& spec) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopped_) throw EpisodeError("stopped before episode " + std::to_string(spec.episode));
    episode_ = spec.episode;
    rewards_.clear();
    received_.clear();
    controller_.clear();
    transitions_.clear();
    ended_ = false;
  }
  reset(reference_reset_, spec);
  reset(plant_reset_, spec);  // the plant publishes step 0 before it answers

  std::unique_lock<std::mutex> lock(mutex_);
  // In slices, so a shutdown (roslaunch ending the graph when a required
  // node died) ends the wait at once.
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(episode_timeout_.toSec());
  bool completed = false;
  while (!completed && !stopped_ && ros::ok() && std::chrono::steady_clock::now() < deadline)
    completed = episode_ended_.wait_for(lock, std::chrono::milliseconds(100), [this] {
      return stopped_ || complete();
    }) && !stopped_;
  if (stopped_) throw EpisodeError("stopped in episode " + std::to_string(spec.episode));
  if (!completed && !ros::ok())
    throw EpisodeError("episode " + std::to_string(spec.episode) +
                       ": the node was shut down before it ended");
  if (!completed)
    throw EpisodeError("episode " + std::to_string(spec.episode) + " did not end within " +
                       std::to_string(episode_timeout_.toSec()) + " s (" +
                       std::to_string(std::count(received_.begin(), received_.end(), true)) +
                       " steps, " + std::to_string(transitions_.size()) + " transitions received" +
                       (controller_.empty() ? ", no ClutchTorque)" : ")"));
  const auto missing = std::find(received_.begin(), received_.end(), false);
  if (missing != received_.end())
    throw EpisodeError("episode " + std::to_string(spec.episode) + ": no ShaftSpeeds of step " +
                       std::to_string(missing - received_.begin() + 1));
  PlayedEpisode played{rewards_, controller_, {}};
  for (auto& [step, transition] : transitions_) played.transitions.push_back(std::move(transition));
  return played;
}

bool EpisodeClient::complete() const {
  // The ClutchTorque messages come on their own connection and may trail the
  // final ShaftSpeeds: wait for the controller's name too.
  if (!ended_ || controller_.empty()) return false;
  if (!collect_transitions_) return true;
  const std::size_t steps = rewards_.size();
  return transitions_.size() == steps && (steps == 0 || transitions_.rbegin()->first == steps - 1);
}

void EpisodeClient::onSpeeds(const ShaftSpeeds::ConstPtr& speeds) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (speeds->episode != episode_) return;
  if (speeds->step > 0) {
    if (speeds->step > rewards_.size()) {
      rewards_.resize(speeds->step);
      received_.resize(speeds->step, false);
    }
    rewards_[speeds->step - 1] = speeds->reward;
    received_[speeds->step - 1] = true;
  }
  if (speeds->episode_end) {
    ended_ = true;
    episode_ended_.notify_one();
  }
}

void EpisodeClient::onTransition(const Transition::ConstPtr& transition) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (transition->episode != episode_) return;
  transitions_[transition->step] = *transition;
  episode_ended_.notify_one();
}

void EpisodeClient::onTorque(const ClutchTorque::ConstPtr& torque) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (torque->episode != episode_ || !controller_.empty()) return;
  controller_ = torque->controller;
  episode_ended_.notify_one();
}

}  // namespace ppo_tracking::nodes
