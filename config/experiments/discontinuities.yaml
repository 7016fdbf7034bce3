# Smooth references plus a square wave with 1..19 sign changes (jumps of
# 1 rad/s); PT1 lag on the clutch torque and a torque penalty.
experiment:
  name: discontinuities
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
