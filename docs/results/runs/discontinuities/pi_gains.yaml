# Written by fit_pi_gains: grid search, then Ceres LBFGS.
pi_gains:
  experiment: discontinuities
  proportional: 18.762169799859755
  integral: -25.887751406015727
  mean_training_cost: 11.547322647299952
