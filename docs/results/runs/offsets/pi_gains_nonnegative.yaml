# Written by fit_pi_gains: grid search, then Ceres LBFGS.
pi_gains:
  experiment: offsets
  proportional: 27.684370056664921
  integral: 0
  error_reference: current
  conditional_integration: false
  mean_training_cost: 0.096711836153764802
