# The discontinuity experiment with domain randomisation per training episode.
# Smooth references plus a square wave with 1..19 sign changes (jumps of
# 1 rad/s); PT1 lag on the clutch torque and a torque penalty.
experiment:
  name: discontinuities_robust
  reference:
    class: discontinuities
    steps: 100
    knots: 8
    knot_amplitude: 1.0
    offsets: [209.0]
    min_jumps: 1
    max_jumps: 19
    jump_amplitude: 0.5
  reward_beta: 0.000333333333333333
  lag:
    enabled: true
    cutoff_frequency: 100.0
  seeds:
    training: 1001
    evaluation: 2001
    test: 3001
  training_references: 2000
  test_references: 100
  # Robust training (beyond the paper): every training episode is played on
  # a plant drawn from these ranges, from stream (run, episode) of the seed;
  # evaluation and test references are played on the nominal plant. The
  # ranges cover the robustness study's scenarios (config/robustness.yaml).
  randomisation:
    seed: 5001
    input_inertia_scale: [0.9, 1.1]   # J_in
    output_damping_scale: [0.8, 1.2]  # eta
    measurement_noise: [0.0, 0.2]     # std on w_in, w_out, rad/s
    capacity_limit: [30.0, 60.0]      # largest T_cap, Nm
