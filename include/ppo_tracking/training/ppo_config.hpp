#pragma once

#include <cstdint>
#include <string>

#include "ppo_tracking/ppo/ppo_hyper_parameters.hpp"

namespace ppo_tracking {

// The paper's simulation procedure: K independent runs of E episodes, each
// followed by the update epochs, with an evaluation every few episodes.
struct TrainingProtocol {
  int runs = 15;
  int episodes = 2000;
  int epochs_per_episode = 100;
  int evaluation_period = 10;
  std::uint64_t seed = 1;
  int checkpoint_period = 100;
  int progress_period = 100;
};

struct PpoConfig {
  PpoHyperParameters agent;
  TrainingProtocol training;
};

// config/ppo.yaml; ConfigError names the file, line and key.
PpoConfig loadPpoConfig(const std::string& path);
// `config` as the YAML loadPpoConfig reads (same keys, from one list),
// numbers with 17 significant digits so they read back exactly.
std::string ppoConfigYaml(const PpoConfig& config);

}  // namespace ppo_tracking
