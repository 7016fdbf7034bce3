# Written by fit_pi_gains: grid search, then Ceres LBFGS.
pi_gains:
  experiment: smooth
  proportional: 27.718452577605625
  integral: 0
  error_reference: current
  conditional_integration: false
  mean_training_cost: 0.095181953871773126
