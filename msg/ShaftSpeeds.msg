# The plant's state at step k of an episode, published by the plant node once
# per step (k = 0 right after a reset, then after every applied torque). It
# carries no reward: r_k-1 is computed where this message meets the
# ReferenceHorizon of the same step (trackingReward, docs/ros_interface.md).
std_msgs/Header header  # stamp: simulated time in lock-step, wall time in real time
uint32 episode          # index of the episode (set by ResetEpisode)
uint32 step             # k = 0 .. K
float64 w_in            # input shaft speed w_in,k, rad/s
float64 w_out           # output shaft speed w_out,k, rad/s
float64 slip            # w_in,k - theta w_out,k, rad/s
float64 lagged_torque   # T'_cl,k-1: state of the clutch-torque lag, Nm (T_in at k = 0)
float64 clutch_torque   # T_cl,k-1 the plant applied in the step that led here, before any lag, Nm (0 at k = 0)
float64 input_torque    # T_in,k-1 acting in that step, Nm (T_in of the episode at k = 0)
bool episode_end        # true at k = K: no torque is expected for this step
