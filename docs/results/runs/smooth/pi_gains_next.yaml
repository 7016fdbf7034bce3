# Written by fit_pi_gains: grid search, then Ceres LBFGS.
pi_gains:
  experiment: smooth
  proportional: 20.899999999943532
  integral: -1.8316489870781518e-08
  error_reference: next
  conditional_integration: false
  mean_training_cost: 5.9484210010625387e-05
