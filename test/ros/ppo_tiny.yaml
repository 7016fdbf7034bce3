# A PPO config small enough for rostests: the paper's hyper-parameters with
# tiny networks and a short protocol.
ppo:
  actor_hidden_sizes: [16, 8]
  critic_hidden_sizes: [16, 8]
  actor_learning_rate: 5.0e-5
  critic_learning_rate: 1.5e-3
  batch_size: 100
  replay_buffer_size: 10000
  initial_std: 10.0
  clip: 0.1
  target_smoothing: 0.001
  target_update_period: 2
  entropy_coefficient: 0.01
  discount: 0.7
  gae_lambda: 0.0
  actor_output_bias: 20.0
training:
  runs: 1
  episodes: 6
  epochs_per_episode: 5
  evaluation_period: 2
  seed: 1
  checkpoint_period: 4
  progress_period: 2
