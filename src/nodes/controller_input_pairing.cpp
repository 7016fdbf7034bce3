#include "ppo_tracking/nodes/controller_input_pairing.hpp"

#include <ros/console.h>

#include <string>

namespace ppo_tracking::nodes {

namespace {

std::string describe(const char* type, std::uint32_t episode, std::uint32_t step) {
  return std::string(type) + " (episode " + std::to_string(episode) + ", step " +
         std::to_string(step) + ")";
}

}  // namespace

ControllerInputPairing::ControllerInputPairing(int horizon, ros::WallDuration timeout,
                                               InputStatistics& statistics, Handler handler)
    : horizon_values_(static_cast<std::size_t>(horizon) + 1),
      timeout_(timeout),
      statistics_(statistics),
      handler_(std::move(handler)) {}

template <typename Message>
bool ControllerInputPairing::accept(PendingMap<Message>& pending, const Message& message,
                                    const char* type, ros::WallTime now) {
  const StepKey key{message.episode, message.step};
  const std::string subject = describe(type, message.episode, message.step);
  if (last_handed_on_ && key <= *last_handed_on_) {
    const bool older_episode = key.first < last_handed_on_->first;
    statistics_.reject(older_episode ? "older episode" : "stale step", subject,
                       "the controller has acted on episode " +
                           std::to_string(last_handed_on_->first) + " step " +
                           std::to_string(last_handed_on_->second));
    return false;
  }
  if (!pending.emplace(key, Pending<Message>{message, now}).second) {
    statistics_.reject("duplicate step", subject, "one is already waiting for its partner");
    return false;
  }
  return true;
}

void ControllerInputPairing::addSpeeds(const ShaftSpeeds& speeds, ros::WallTime now) {
  statistics_.received();
  if (accept(speeds_, speeds, "ShaftSpeeds", now)) handOnIfPaired({speeds.episode, speeds.step});
}

void ControllerInputPairing::addHorizon(const ReferenceHorizon& horizon, ros::WallTime now) {
  statistics_.received();
  if (horizon.values.size() != horizon_values_) {
    statistics_.reject("wrong horizon length",
                       describe("ReferenceHorizon", horizon.episode, horizon.step),
                       std::to_string(horizon.values.size()) +
                           " values, expected N + 1 = " + std::to_string(horizon_values_));
    return;
  }
  if (accept(horizons_, horizon, "ReferenceHorizon", now))
    handOnIfPaired({horizon.episode, horizon.step});
}

void ControllerInputPairing::handOnIfPaired(const StepKey& key) {
  const auto speeds = speeds_.find(key);
  const auto horizon = horizons_.find(key);
  if (speeds == speeds_.end() || horizon == horizons_.end()) return;
  const ShaftSpeeds paired_speeds = std::move(speeds->second.message);
  const ReferenceHorizon paired_horizon = std::move(horizon->second.message);
  speeds_.erase(speeds);
  horizons_.erase(horizon);
  last_handed_on_ = key;
  handler_(paired_speeds, paired_horizon);
}

template <typename Message>
void ControllerInputPairing::dropExpired(PendingMap<Message>& pending, const char* type,
                                         const char* partner, ros::WallTime now) {
  for (auto it = pending.begin(); it != pending.end();) {
    if (now - it->second.arrival <= timeout_) {
      ++it;
      continue;
    }
    ROS_WARN("no %s for episode %u step %u within %.2f s: dropping its %s", partner,
             it->first.first, it->first.second, timeout_.toSec(), type);
    statistics_.timedOut();
    it = pending.erase(it);
  }
}

void ControllerInputPairing::dropExpired(ros::WallTime now) {
  dropExpired(speeds_, "ShaftSpeeds", "ReferenceHorizon", now);
  dropExpired(horizons_, "ReferenceHorizon", "ShaftSpeeds", now);
}

}  // namespace ppo_tracking::nodes
