# The paper's PI gains for the discontinuity experiment in the paper's form,
# PI+1 (error on r_k+1), so the rostests need no fit.
pi_gains:
  experiment: discontinuities
  proportional: 18.53
  integral: 5.67
  error_reference: next
  conditional_integration: false
  mean_training_cost: 0.0
