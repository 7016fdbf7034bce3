# Written by fit_pi_gains: grid search, then Ceres LBFGS.
pi_gains:
  experiment: offsets
  proportional: 27.705755281801803
  integral: -7.8946845962583936
  mean_training_cost: 0.096489268319849261
