# Smooth references shifted by one of five offsets (about 1040 .. 4880 rpm).
experiment:
  name: offsets
  reference:
    class: offsets
    steps: 100
    knots: 8
    knot_amplitude: 1.0
    offsets: [109.0, 209.0, 309.0, 409.0, 509.0]
  reward_beta: 0.0
  lag:
    enabled: false
    cutoff_frequency: 100.0
  seeds:
    training: 1002
    evaluation: 2002
    test: 3002
  training_references: 2000
  test_references: 100
