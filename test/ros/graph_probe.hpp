#pragma once

// Helpers of the rostest nodes: a log of the messages a topic carried, and
// polling of a node's ~get_statistics.

#include <gtest/gtest.h>
#include <ros/ros.h>

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "ppo_tracking/GetStatistics.h"

namespace ppo_tracking::test {

// Every message of one topic, looked up by (episode, step). Needs a spinner.
template <typename Message>
class MessageLog {
 public:
  MessageLog(ros::NodeHandle& handle, const std::string& topic)
      : subscriber_(handle.subscribe(topic, 1000, &MessageLog::onMessage, this,
                                     ros::TransportHints().tcpNoDelay())) {}

  std::optional<Message> waitFor(std::uint32_t episode, std::uint32_t step, double seconds) {
    std::unique_lock<std::mutex> lock(mutex_);
    std::optional<Message> found;
    arrived_.wait_for(lock, std::chrono::duration<double>(seconds), [&] {
      found = find(episode, step);
      return found.has_value();
    });
    return found;
  }

  std::size_t count(std::uint32_t episode, std::uint32_t step) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::size_t n = 0;
    for (const Message& m : messages_) n += m.episode == episode && m.step == step;
    return n;
  }

  const ros::Subscriber& subscriber() const { return subscriber_; }

 private:
  void onMessage(const typename Message::ConstPtr& message) {
    std::lock_guard<std::mutex> lock(mutex_);
    messages_.push_back(*message);
    arrived_.notify_all();
  }

  std::optional<Message> find(std::uint32_t episode, std::uint32_t step) const {
    for (const Message& m : messages_)
      if (m.episode == episode && m.step == step) return m;
    return std::nullopt;
  }

  std::mutex mutex_;
  std::condition_variable arrived_;
  std::vector<Message> messages_;
  ros::Subscriber subscriber_;
};

inline GetStatistics::Response statistics(const std::string& service) {
  GetStatistics call;
  if (!ros::service::call(service, call)) ADD_FAILURE() << "call of " << service << " failed";
  return call.response;
}

inline std::uint64_t rejections(const GetStatistics::Response& statistics,
                                const std::string& reason) {
  for (std::size_t i = 0; i < statistics.reasons.size(); ++i)
    if (statistics.reasons[i] == reason) return statistics.counts[i];
  return 0;
}

// Polls until `reason` has been counted `count` times, up to two seconds.
inline bool waitForRejections(const std::string& service, const std::string& reason,
                              std::uint64_t count) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(2.0);
  while (ros::WallTime::now() < deadline) {
    if (rejections(statistics(service), reason) >= count) return true;
    ros::WallDuration(0.01).sleep();
  }
  return false;
}

}  // namespace ppo_tracking::test
