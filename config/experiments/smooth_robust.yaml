# The smooth experiment with domain randomisation per training episode.
# Class of smooth references: cubic splines through 8 knots around 2000 rpm.
experiment:
  name: smooth_robust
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
    training: 1000
    evaluation: 2000
    test: 3000
  training_references: 2000
  test_references: 100
  # Robust training (beyond the paper): every training episode is played on
  # a plant drawn from these ranges, from stream (run, episode) of the seed;
  # evaluation and test references are played on the nominal plant. The
  # ranges cover the robustness study's scenarios (config/robustness.yaml).
  randomisation:
    seed: 5000
    input_inertia_scale: [0.9, 1.1]   # J_in
    output_damping_scale: [0.8, 1.2]  # eta
    measurement_noise: [0.0, 0.2]     # std on w_in, w_out, rad/s
    capacity_limit: [30.0, 60.0]      # largest T_cap, Nm
