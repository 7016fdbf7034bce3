# The paper's PI gains for the smooth experiment, in fit_pi_gains' format,
# so the rostests need no fit.
pi_gains:
  experiment: smooth
  proportional: 20.88
  integral: 11.08
  mean_training_cost: 0.0
