# Written by fit_pi_gains: grid search, then Ceres LBFGS.
pi_gains:
  experiment: smooth
  proportional: 27.713483381686512
  integral: -7.8531210406927041
  mean_training_cost: 0.094962414252198715
