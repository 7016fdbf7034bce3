#pragma once

#include <cstdint>
#include <vector>

namespace ppo_tracking {

// The paper's Table "Parameters used in the PPO algorithm", plus what
// PROTOCOL.md settles. Plain data: loading it from a config is the caller's job.
struct PpoHyperParameters {
  std::vector<int> actor_hidden_sizes{400, 300};
  std::vector<int> critic_hidden_sizes{400, 300};
  double actor_learning_rate = 5e-5;     // alpha_a
  double critic_learning_rate = 1.5e-3;  // alpha_c
  int batch_size = 100;                  // L
  int replay_buffer_size = 10000;
  double initial_std = 10.0;
  double clip = 0.1;                  // c
  double target_smoothing = 0.001;    // tau
  int target_update_period = 2;       // m: soft update after every m-th epoch
  double entropy_coefficient = 0.01;  // mu
  double discount = 0.7;              // gamma
  double gae_lambda = 0.0;            // lambda; > 0 trains on contiguous windows
  double actor_output_bias = 20.0;    // T_in: the untrained policy holds w_in
  std::uint64_t seed = 1;             // network initialisation
};

}  // namespace ppo_tracking
