#pragma once

#include "ppo_tracking/ppo/mlp.hpp"

namespace ppo_tracking {

// How far two float evaluations of the same network on the same float input
// can be apart, when each
//   - computes every pre-activation W_l a + b_l in float, summing in any
//     order, with or without fused multiply-adds: error <= gamma_(n+1) (sum
//     |w||a| + |b|), gamma_m = m u / (1 - m u), u = 2^-24, n = fan-in
//     (Higham, Accuracy and Stability of Numerical Algorithms, 3.1);
//   - computes tanh within kTanhUlps ulp (Eigen's rational approximation:
//     "a couple of ulps", up to about 4.5 ulp next to its clamp; glibc's
//     tanhf: 2 ulp), i.e. relative error <= 2 kTanhUlps u;
//   - computes relu, -relu and linear exactly.
// Propagated layer by layer: d_l <= (1 + gamma) |W_l| d_(l-1) + 2 gamma
// (|W_l| A_(l-1) + |b_l|), then through tanh (1-Lipschitz) plus both tanh
// errors, with A_0 = |input| and A_l = 1 after a tanh. Returns the bound on
// the outputs' largest difference; max(0, .) does not widen it.
constexpr double kTanhUlps = 8.0;
double roundingBound(const Mlp<float>& network, const float* input);

}  // namespace ppo_tracking
