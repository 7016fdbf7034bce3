# Written by fit_pi_gains: grid search, then Ceres LBFGS.
pi_gains:
  experiment: compliant_offsets
  proportional: 7.0883553942088309
  integral: 0
  error_reference: current
  conditional_integration: false
  mean_training_cost: 4.4905455768976985
