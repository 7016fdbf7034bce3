# Written by fit_pi_gains: grid search, then Ceres LBFGS.
pi_gains:
  experiment: smooth
  proportional: 20.900000000003804
  integral: 0
  error_reference: next
  conditional_integration: false
  mean_training_cost: 5.9484210010625387e-05
