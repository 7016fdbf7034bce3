# Written by fit_pi_gains: grid search, then Ceres LBFGS.
pi_gains:
  experiment: discontinuities
  proportional: 18.606126150846162
  integral: -10.469209917238267
  error_reference: next
  conditional_integration: false
  mean_training_cost: 1.471792405932179
