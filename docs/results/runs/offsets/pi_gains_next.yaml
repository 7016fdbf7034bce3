# Written by fit_pi_gains: grid search, then Ceres LBFGS.
pi_gains:
  experiment: offsets
  proportional: 20.899999999963633
  integral: -1.1574294608596722e-08
  error_reference: next
  conditional_integration: false
  mean_training_cost: 8.943421499402322e-05
