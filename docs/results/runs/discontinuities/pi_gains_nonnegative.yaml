# Written by fit_pi_gains: grid search, then Ceres LBFGS.
pi_gains:
  experiment: discontinuities
  proportional: 18.778666981117063
  integral: 0
  error_reference: current
  conditional_integration: false
  mean_training_cost: 11.69293200525652
