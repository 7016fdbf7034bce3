#pragma once

// Policies for the rostests of the PPO nodes: the weights of a seeded run of
// a small PPO config, briefly trained headless, and the node's load_policy.

#include <gtest/gtest.h>
#include <ros/ros.h>

#include <string>

#include "ppo_tracking/LoadPolicy.h"
#include "ppo_tracking/experiment.hpp"
#include "ppo_tracking/training/ppo_config.hpp"
#include "ppo_tracking/training/training_run.hpp"

namespace ppo_tracking::test {

inline PolicyWeights trainedWeights(const Experiment& experiment, const std::string& argument,
                                    const std::string& ppo_config, int episodes) {
  TrainingRun run(experiment, ArgumentLayout::parse(argument, experiment.plant().operating_point),
                  loadPpoConfig(ppo_config), 0);
  for (int episode = 0; episode < episodes; ++episode) run.trainEpisode();
  return run.currentWeights();
}

inline LoadPolicy::Response loadPolicy(const std::string& path) {
  LoadPolicy call;
  call.request.path = path;
  if (!ros::service::call("/ppo_policy/load_policy", call))
    ADD_FAILURE() << "call of /ppo_policy/load_policy failed";
  return call.response;
}

}  // namespace ppo_tracking::test
