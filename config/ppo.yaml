# PPO hyper-parameters: the paper's Table "Parameters used in the PPO
# algorithm" plus what PROTOCOL.md settles.
ppo:
  actor_hidden_sizes: [400, 300]     # tanh, tanh, ReLU output (Gaussian mean)
  critic_hidden_sizes: [400, 300]    # tanh, tanh, -ReLU output
  actor_learning_rate: 5.0e-5
  critic_learning_rate: 1.5e-3
  batch_size: 100
  replay_buffer_size: 10000
  initial_std: 10.0
  clip: 0.1
  target_smoothing: 0.001            # tau
  target_update_period: 2            # m
  entropy_coefficient: 0.01
  discount: 0.7                      # gamma
  gae_lambda: 0.0
  actor_output_bias: 20.0            # T_in: the untrained policy holds w_in
# The simulation procedure of the paper's Section "Simulation procedure".
training:
  runs: 15
  episodes: 2000
  epochs_per_episode: 100
  evaluation_period: 10              # evaluate the mean action every 10th episode
  seed: 1                            # run r draws its streams from (seed, r)
  checkpoint_period: 100             # episodes between checkpoints
  progress_period: 100               # episodes between progress lines
