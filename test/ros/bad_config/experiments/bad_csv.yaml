# A csv experiment whose CSV the core refuses: a reset to it must be a
# counted refusal of the plant, not an exception out of the service.
experiment:
  name: bad_csv
  reference:
    class: csv
    csv_path: bad.csv
  reward_beta: 0.0
  lag:
    enabled: false
    cutoff_frequency: 100.0
  seeds:
    training: 1
    evaluation: 2
    test: 3
  training_references: 1
  test_references: 1
