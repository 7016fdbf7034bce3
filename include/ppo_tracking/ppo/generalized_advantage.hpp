#pragma once

#include <cstdint>

namespace ppo_tracking {

// GAE over n transitions in time order:
//   A_k = delta_k + gamma * lambda * A_{k+1}   if transition k+1 continues k,
//   A_k = delta_k                              otherwise (episode boundary or
//                                              a gap in the batch).
// continues[k] says whether transition k+1 is the step right after k in the
// same episode; delta_k = r_k + gamma V(s_k+1) - V(s_k).
template <typename Scalar>
void generalizedAdvantage(const Scalar* td_errors, const std::uint8_t* continues, int n,
                          Scalar gamma_lambda, Scalar* advantages) {
  Scalar next = 0;
  for (int k = n - 1; k >= 0; --k) {
    const bool bootstraps = k + 1 < n && continues[k] && gamma_lambda != Scalar(0);
    advantages[k] = bootstraps ? td_errors[k] + gamma_lambda * next : td_errors[k];
    next = advantages[k];
  }
}

}  // namespace ppo_tracking
