# Written by fit_pi_gains: grid search, then Ceres LBFGS.
pi_gains:
  experiment: compliant_offsets
  proportional: 6.902279976176632
  integral: 0
  error_reference: next
  conditional_integration: false
  mean_training_cost: 3.7020054150744226
