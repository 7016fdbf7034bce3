# Written by fit_pi_gains: grid search, then Ceres LBFGS.
pi_gains:
  experiment: discontinuities
  proportional: 18.560296890565883
  integral: 0
  error_reference: next
  conditional_integration: false
  mean_training_cost: 1.4772491045624883
