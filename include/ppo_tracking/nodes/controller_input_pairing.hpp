#pragma once

#include <ros/wall_timer.h>

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <utility>

#include "ppo_tracking/ReferenceHorizon.h"
#include "ppo_tracking/ShaftSpeeds.h"
#include "ppo_tracking/nodes/input_statistics.hpp"

namespace ppo_tracking::nodes {

// Pairs a controller's two inputs of one plant step, the ShaftSpeeds and the
// ReferenceHorizon of (episode, step k), by their indices, whatever order
// they arrive in, and hands each pair on exactly once (the episode's final
// state too: the controller loop decides what to do with it). Rejects (and
// counts) horizons of the wrong length, duplicates, and inputs of a step at
// or before the last one handed on; drops an input whose partner has not
// come within the timeout, with a warning. Used by every controller node.
class ControllerInputPairing {
 public:
  using Handler = std::function<void(const ShaftSpeeds&, const ReferenceHorizon&)>;

  ControllerInputPairing(int horizon, ros::WallDuration timeout, InputStatistics& statistics,
                         Handler handler);

  void addSpeeds(const ShaftSpeeds& speeds, ros::WallTime now);
  void addHorizon(const ReferenceHorizon& horizon, ros::WallTime now);
  void dropExpired(ros::WallTime now);

 private:
  using StepKey = std::pair<std::uint32_t, std::uint32_t>;  // (episode, step)
  template <typename Message>
  struct Pending {
    Message message;
    ros::WallTime arrival;
  };
  template <typename Message>
  using PendingMap = std::map<StepKey, Pending<Message>>;

  template <typename Message>
  bool accept(PendingMap<Message>& pending, const Message& message, const char* type,
              ros::WallTime now);
  template <typename Message>
  void dropExpired(PendingMap<Message>& pending, const char* type, const char* partner,
                   ros::WallTime now);
  void handOnIfPaired(const StepKey& key);

  std::size_t horizon_values_;  // N + 1
  ros::WallDuration timeout_;
  InputStatistics& statistics_;
  Handler handler_;
  PendingMap<ShaftSpeeds> speeds_;
  PendingMap<ReferenceHorizon> horizons_;
  std::optional<StepKey> last_handed_on_;
};

}  // namespace ppo_tracking::nodes
