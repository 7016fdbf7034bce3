#pragma once

#include <ros/publisher.h>
#include <ros/subscriber.h>
#include <ros/wall_timer.h>

#include <cstdint>
#include <string>

namespace ppo_tracking::nodes {

// A lock-step message published before its subscriber is connected is lost
// and stalls the loop, so every lock-step publisher first waits for the
// peers it expects. These wait in the caller's thread (connections are made
// by roscpp's own threads) until the peers are there, ROS shuts down or the
// timeout passes.
bool waitForSubscribers(const ros::Publisher& publisher, std::uint32_t count,
                        ros::WallDuration timeout);
bool waitForPublishers(const ros::Subscriber& subscriber, std::uint32_t count,
                       ros::WallDuration timeout);

// "shaft_speeds has 1 of 3 subscribers" for warnings and refusals.
std::string describeSubscribers(const ros::Publisher& publisher, std::uint32_t expected);
std::string describePublishers(const ros::Subscriber& subscriber, std::uint32_t expected);

}  // namespace ppo_tracking::nodes
