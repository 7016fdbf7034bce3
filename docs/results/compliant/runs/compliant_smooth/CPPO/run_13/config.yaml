# The simple drive train of the paper (Table "Parameters of the simple drive
# train model"); speeds in rad/s, torques in Nm.
plant:
  input_inertia: 0.209        # J_in, kg m^2
  output_inertia: 86.6033     # J_out, kg m^2
  transmission_ratio: 10.02   # theta
  input_torque: 20.0          # T_in
  output_damping: 2.0         # eta, Nms/rad
  time_step: 0.01             # dT, s
  initial_slip: 108.8         # w_in,0 - theta w_out,0 (PROTOCOL.md "Initial state")
  # Fixed centring of the global argument entries (PROTOCOL.md "Inputs").
  operating_point:
    input_speed: 209.0
    output_speed: 10.0
  # A registered plant class (docs/PROTOCOL.md "Plant classes").
  class: drive_train

# The paper's experiment of the same name (its references, reward and lag
# section) on the compliant plant (config/plants/compliant_drive_train.yaml,
# PROTOCOL.md "Compliant plant"), with seeds of its own. The lag section
# describes the rigid model (the mismatched oracle's); the plant's own
# actuator is its lag.
# Class of smooth references: cubic splines through 8 knots around 2000 rpm.
experiment:
  name: compliant_smooth
  plant: compliant_drive_train
  reference:
    class: smooth
    steps: 100
    knots: 8
    knot_amplitude: 1.0
    offsets: [209.0]
  reward_beta: 0.0
  lag:
    enabled: false
    cutoff_frequency: 100.0
  seeds:
    training: 1100
    evaluation: 2100
    test: 3100
  training_references: 2000
  test_references: 100

ppo:
  actor_hidden_sizes: [400, 300]
  critic_hidden_sizes: [400, 300]
  actor_learning_rate: 5.0000000000000002e-05
  critic_learning_rate: 0.0015
  batch_size: 100
  replay_buffer_size: 10000
  initial_std: 10
  clip: 0.10000000000000001
  target_smoothing: 0.001
  target_update_period: 2
  entropy_coefficient: 0.01
  discount: 0.69999999999999996
  gae_lambda: 0
  actor_output_bias: 20
training:
  runs: 15
  episodes: 2000
  epochs_per_episode: 100
  evaluation_period: 10
  evaluation_references: 1
  seed: 1
  checkpoint_period: 100
  progress_period: 100
