#include "ppo_tracking/nodes/evaluator.hpp"

#include <ros/console.h>

#include "ppo_tracking/control/evaluation.hpp"
#include "ppo_tracking/io/atomic_file.hpp"

namespace ppo_tracking::nodes {

EvaluatorNode::EvaluatorNode(ros::NodeHandle& handle, ros::NodeHandle& private_handle)
    : EvaluatorNode(handle, ParameterReader(private_handle)) {}

EvaluatorNode::EvaluatorNode(ros::NodeHandle& handle, const ParameterReader& parameters)
    : experiment_(parameters.text("experiment")),
      reference_set_(
          parameters.choice("reference_set", {"training", "evaluation", "test"}, "test")),
      first_reference_(parameters.integer("first_reference", 0, 1000000, 0)),
      episodes_(parameters.integer("episodes", 1, 1000000)),
      first_episode_(parameters.integer("first_episode", 1, 1000000000, 1)),
      output_(parameters.text("output", "")),
      start_timeout_(parameters.seconds("start_timeout", 60.0)),
      client_(handle, ros::WallDuration(parameters.seconds("episode_timeout", 10.0))) {}

int EvaluatorNode::run() {
  try {
    client_.waitForServices(start_timeout_);
    ResultRow row{"", {}, 1};
    for (std::uint32_t m = 0; m < episodes_ && ros::ok(); ++m) {
      const EpisodeSpec spec{experiment_, reference_set_, first_reference_ + m, first_episode_ + m};
      const PlayedEpisode played = client_.play(spec);
      const double episodic_reward = episodicReward(played);
      row.label = played.controller;
      row.rewards.push_back(episodic_reward);
      ROS_INFO("episode %u (%s reference %u, %s): episodic reward %.9g", spec.episode,
               reference_set_.c_str(), spec.reference_index, row.label.c_str(), episodic_reward);
    }
    const RewardStatistics statistics = rewardStatistics(row.rewards);
    ROS_INFO("%s on %zu %s references of %s: mean episodic reward %.6g, std %.6g",
             row.label.c_str(), statistics.count, reference_set_.c_str(), experiment_.c_str(),
             statistics.mean, statistics.std);
    if (!output_.empty()) {
      writeFileAtomically(output_, resultTableJson(experiment_, {row}));
      ROS_INFO("wrote %s", output_.c_str());
    }
    return 0;
  } catch (const std::exception& e) {
    ROS_ERROR("evaluation stopped: %s", e.what());
    return 1;
  }
}

}  // namespace ppo_tracking::nodes
