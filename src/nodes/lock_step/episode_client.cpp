#include "ppo_tracking/nodes/lock_step/episode_client.hpp"

#include <ros/init.h>
#include <ros/service.h>
#include <ros/transport_hints.h>

#include <chrono>
#include <condition_variable>
#include <memory>
#include <numeric>
#include <thread>

#include "ppo_tracking/ResetEpisode.h"
#include "ppo_tracking/nodes/lock_step/peer_connections.hpp"
#include "ppo_tracking/plant/reward.hpp"

namespace ppo_tracking::nodes {

namespace {

// ros::ServiceClient::call has no timeout, and a stopped peer (SIGSTOP)
// keeps its connection open: the call runs on its own thread, and one that
// does not answer within `timeout` is left to end with roscpp's shutdown.
bool callWithin(ros::ServiceClient service, ResetEpisode& reset, ros::WallDuration timeout) {
  struct Call {
    std::mutex mutex;
    std::condition_variable answered;
    bool done = false;
    bool ok = false;
    ResetEpisode reset;
  };
  auto call = std::make_shared<Call>();
  call->reset = reset;
  std::thread caller([call, service]() mutable {
    const bool ok = service.call(call->reset);
    std::lock_guard<std::mutex> lock(call->mutex);
    call->ok = ok;
    call->done = true;
    call->answered.notify_one();
  });
  std::unique_lock<std::mutex> lock(call->mutex);
  if (!call->answered.wait_for(lock, std::chrono::duration<double>(timeout.toSec()),
                               [&] { return call->done; })) {
    lock.unlock();
    caller.detach();
    throw EpisodeError(service.getService() + " did not answer within " +
                       std::to_string(timeout.toSec()) + " s");
  }
  lock.unlock();
  caller.join();
  reset = call->reset;
  return call->ok;
}

}  // namespace

double episodicReward(const PlayedEpisode& episode) {
  return std::accumulate(episode.rewards.begin(), episode.rewards.end(), 0.0);
}

EpisodeClient::EpisodeClient(const ros::NodeHandle& handle, ros::WallDuration episode_timeout,
                             double reward_beta, EpisodeCollection collection)
    : handle_(handle),
      episode_timeout_(episode_timeout),
      reward_beta_(reward_beta),
      collection_(collection) {
  // A nodelet's handle has its callback group's queue, served by the group's
  // thread; an executable's has the global queue, which nothing spins while
  // its run() holds the main thread.
  const bool own_queue = handle_.getCallbackQueue() == ros::getGlobalCallbackQueue();
  if (own_queue) handle_.setCallbackQueue(&queue_);
  speeds_ = handle_.subscribe("shaft_speeds", 1000, &EpisodeClient::onSpeeds, this,
                              ros::TransportHints().tcpNoDelay());
  horizon_ = handle_.subscribe("reference_horizon", 1000, &EpisodeClient::onHorizon, this,
                               ros::TransportHints().tcpNoDelay());
  if (collection_.controller_name)
    torque_ = handle_.subscribe("clutch_torque", 1000, &EpisodeClient::onTorque, this,
                                ros::TransportHints().tcpNoDelay());
  if (collection_.transitions)
    transition_ = handle_.subscribe("transitions", 1000, &EpisodeClient::onTransition, this,
                                    ros::TransportHints().tcpNoDelay());
  if (own_queue) spinner_.emplace(1, &queue_).start();
}

void EpisodeClient::waitForServices(ros::WallDuration timeout) {
  peer_timeout_ = timeout;
  reference_reset_ = connectService<ResetEpisode>(handle_, "reference/reset_episode", timeout);
  plant_reset_ = connectService<ResetEpisode>(handle_, "plant/reset_episode", timeout);
}

ResetEpisode::Response EpisodeClient::reset(ros::ServiceClient& service, const EpisodeSpec& spec,
                                            const ResetEpisode::Response& reference) {
  ResetEpisode reset;
  reset.request.experiment = spec.experiment;
  reset.request.reference_set = spec.reference_set;
  reset.request.reference_index = spec.reference_index;
  reset.request.episode = spec.episode;
  reset.request.steps = reference.steps;
  reset.request.initial_input_speed = reference.initial_input_speed;
  const ros::WallTime deadline = ros::WallTime::now() + peer_timeout_;
  for (;;) {
    if (!callWithin(service, reset, episode_timeout_))
      throw EpisodeError("call of " + service.getService() + " failed");
    if (reset.response.ok || !reset.response.retry || ros::WallTime::now() > deadline) break;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stopped_) throw EpisodeError("stopped before episode " + std::to_string(spec.episode));
    }
    if (!ros::ok()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (!reset.response.ok)
    throw EpisodeError(service.getService() + " refused episode " + std::to_string(spec.episode) +
                       ": " + reset.response.message +
                       (reset.response.retry ? " (peers not connected after " +
                                                   std::to_string(peer_timeout_.toSec()) + " s)"
                                             : ""));
  if (reset.response.steps == 0)
    throw EpisodeError(service.getService() + " answered episode " + std::to_string(spec.episode) +
                       " with steps = 0");
  return reset.response;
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
    steps_.clear();
    controller_.clear();
    transitions_.clear();
    ended_ = false;
  }
  const ResetEpisode::Response reference = reset(reference_reset_, spec, {});
  {
    std::lock_guard<std::mutex> lock(mutex_);
    steps_.resize(reference.steps + 1);
    inputs_missing_ = 2 * std::size_t{reference.steps};
  }
  reset(plant_reset_, spec, reference);  // the plant publishes step 0 before it answers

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
  if (!completed) {
    const std::string missing = missingInput();
    throw EpisodeError(
        "episode " + std::to_string(spec.episode) + " did not end within " +
        std::to_string(episode_timeout_.toSec()) + " s (" +
        (ended_ ? "" : "no final ShaftSpeeds, ") + (missing.empty() ? "" : missing + ", ") +
        std::to_string(transitions_.size()) + " transitions received" +
        (collection_.controller_name && controller_.empty() ? ", no ClutchTorque)" : ")"));
  }
  PlayedEpisode played{rewards(), controller_, {}};
  for (auto& [step, transition] : transitions_) played.transitions.push_back(std::move(transition));
  return played;
}

bool EpisodeClient::complete() const {
  // Torques, horizons and transitions come on their own connections and may
  // trail the final ShaftSpeeds: wait for all of them.
  if (!ended_ || inputs_missing_ > 0) return false;
  if (collection_.controller_name && controller_.empty()) return false;
  if (!collection_.transitions) return true;
  const std::size_t steps = steps_.size() - 1;
  return transitions_.size() == steps && (steps == 0 || transitions_.rbegin()->first == steps - 1);
}

std::string EpisodeClient::missingInput() const {
  for (std::size_t k = 1; k < steps_.size(); ++k) {
    if (!steps_[k].plant) return "no ShaftSpeeds of step " + std::to_string(k);
    if (!steps_[k].reference) return "no ReferenceHorizon of step " + std::to_string(k);
  }
  return "";
}

std::vector<double> EpisodeClient::rewards() const {
  std::vector<double> rewards;
  for (std::size_t k = 1; k < steps_.size(); ++k) {
    const PlantOutputs& plant = *steps_[k].plant;
    rewards.push_back(trackingReward(plant.input_speed, *steps_[k].reference, plant.clutch_torque,
                                     reward_beta_, plant.input_torque));
  }
  return rewards;
}

void EpisodeClient::onSpeeds(const ShaftSpeeds::ConstPtr& speeds) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (speeds->episode != episode_ || speeds->step >= steps_.size()) return;
  StepInputs& step = steps_[speeds->step];
  if (speeds->step > 0 && !step.plant) --inputs_missing_;
  step.plant = PlantOutputs{speeds->w_in, speeds->clutch_torque, speeds->input_torque};
  if (speeds->episode_end) ended_ = true;
  notifyIfEnded();
}

void EpisodeClient::onHorizon(const ReferenceHorizon::ConstPtr& horizon) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (horizon->episode != episode_ || horizon->step >= steps_.size() || horizon->values.empty())
    return;
  StepInputs& step = steps_[horizon->step];
  if (horizon->step > 0 && !step.reference) --inputs_missing_;
  step.reference = horizon->values.front();
  notifyIfEnded();
}

void EpisodeClient::onTransition(const Transition::ConstPtr& transition) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (transition->episode != episode_) return;
  transitions_[transition->step] = *transition;
  notifyIfEnded();
}

void EpisodeClient::onTorque(const ClutchTorque::ConstPtr& torque) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (torque->episode != episode_ || !controller_.empty()) return;
  controller_ = torque->controller;
  notifyIfEnded();
}

void EpisodeClient::notifyIfEnded() {
  if (ended_) episode_ended_.notify_one();
}

}  // namespace ppo_tracking::nodes
