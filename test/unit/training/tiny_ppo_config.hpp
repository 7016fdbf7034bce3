#pragma once

#include "../test_config_dir.hpp"
#include "ppo_tracking/training/ppo_config.hpp"

namespace ppo_tracking::testing {

// Small networks and few epochs: the same code paths as the paper's
// protocol, fast enough to run many times.
inline PpoConfig tinyPpoConfig() {
  PpoConfig c = loadPpoConfig(configDir() + "/ppo.yaml");
  c.agent.actor_hidden_sizes = {16, 8};
  c.agent.critic_hidden_sizes = {16, 8};
  c.training.episodes = 6;
  c.training.epochs_per_episode = 5;
  c.training.evaluation_period = 2;
  c.training.checkpoint_period = 2;
  return c;
}

}  // namespace ppo_tracking::testing
