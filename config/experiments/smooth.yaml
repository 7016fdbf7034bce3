# Class of smooth references: cubic splines through 8 knots around 2000 rpm.
experiment:
  name: smooth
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
