# PI gain fit (PROTOCOL.md "PI controller"): a grid over (K_P, K_I), then
# Ceres' LBFGS from the grid's best point.
pi_fit:
  proportional_min: 0.0
  proportional_max: 40.0
  proportional_points: 41
  integral_min: 0.0
  integral_max: 40.0
  integral_points: 41
  max_iterations: 200
