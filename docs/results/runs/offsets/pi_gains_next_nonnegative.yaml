# Written by fit_pi_gains: grid search, then Ceres LBFGS.
pi_gains:
  experiment: offsets
  proportional: 20.900000000001555
  integral: 0
  error_reference: next
  conditional_integration: false
  mean_training_cost: 8.943421499402322e-05
