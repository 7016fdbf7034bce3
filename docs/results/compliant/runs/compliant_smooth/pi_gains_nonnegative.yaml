# Written by fit_pi_gains: grid search, then Ceres LBFGS.
pi_gains:
  experiment: compliant_smooth
  proportional: 7.114803191118825
  integral: 0
  error_reference: current
  conditional_integration: false
  mean_training_cost: 4.59508630846502
