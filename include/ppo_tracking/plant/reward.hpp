#pragma once

namespace ppo_tracking {

// The paper's drive-train reward. Episodic reward = sum over the episode.
// r_k = -(w_in,k+1 - r_k+1)^2 - beta (T_cl,k - T_in)^2
template <typename T>
T trackingReward(T next_input_speed, double next_reference, T clutch_torque, double beta,
                 double input_torque) {
  const T error = next_input_speed - T(next_reference);
  const T effort = clutch_torque - T(input_torque);
  return -(error * error) - T(beta) * effort * effort;
}

}  // namespace ppo_tracking
