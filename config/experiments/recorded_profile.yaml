# A user's recorded profile from a CSV file ("time,value" or "step,value";
# other headers are declared with time_column or step_column, and
# value_column: see README.md), tracked on the nominal plant; every
# reference of the set is this profile.
experiment:
  name: recorded_profile
  reference:
    class: csv
    csv_path: ../references/recorded_profile.csv
  reward_beta: 0.0
  lag:
    enabled: false
    cutoff_frequency: 100.0
  seeds:
    training: 1003
    evaluation: 2003
    test: 3003
  training_references: 1
  test_references: 1
