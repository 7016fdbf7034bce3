#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "ppo_tracking/ppo/gaussian_policy.hpp"

namespace ppo_tracking {

// The two losses of one PPO epoch over a batch of L samples, each with its
// gradient. Samples are the columns of 1 x L row matrices.

template <typename Scalar>
using RowRef = Eigen::Ref<Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>>;
template <typename Scalar>
using ConstRowRef = Eigen::Ref<const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>>;

// C = mean_k (td_target_k - V(s_k))^2, with td_target = r + gamma V'(s') held
// fixed. Writes dC/dV to d_values and returns C.
template <typename Scalar>
Scalar criticLoss(const ConstRowRef<Scalar>& values, const ConstRowRef<Scalar>& td_targets,
                  RowRef<Scalar> d_values) {
  const Scalar batch = static_cast<Scalar>(values.cols());
  d_values = (Scalar(2) / batch) * (values - td_targets);
  return (values - td_targets).squaredNorm() / batch;
}

template <typename Scalar>
struct SurrogateStatistics {
  Scalar objective = 0;      // J: clipped surrogate plus entropy bonus
  Scalar mean_ratio = 0;     // mean p_k
  Scalar clip_fraction = 0;  // share of samples with |p_k - 1| > c
  Scalar entropy = 0;
};

struct SurrogateSettings {
  double clip = 0.1;                  // c
  double entropy_coefficient = 0.01;  // mu
};

// J = mean_k min(p_k A_k, clip(p_k, 1-c, 1+c) A_k) + mu S[pi], with
// p_k = exp(log pi(u_k|s_k) - log pi_old(u_k|s_k)). Writes the gradient of
// the loss -J (which Adam minimises) with respect to the policy means and
// the log standard deviation.
template <typename Scalar>
SurrogateStatistics<Scalar> clippedSurrogate(
    const ConstRowRef<Scalar>& means, Scalar log_std, const ConstRowRef<Scalar>& actions,
    const ConstRowRef<Scalar>& old_log_probabilities, const ConstRowRef<Scalar>& advantages,
    const SurrogateSettings& settings, RowRef<Scalar> d_loss_d_means, Scalar& d_loss_d_log_std) {
  using Policy = GaussianPolicy<Scalar>;
  const Eigen::Index batch = means.cols();
  const Scalar c = static_cast<Scalar>(settings.clip);
  const Scalar mu = static_cast<Scalar>(settings.entropy_coefficient);
  const Scalar inverse_variance = std::exp(Scalar(-2) * log_std);

  SurrogateStatistics<Scalar> statistics;
  Scalar surrogate_sum = 0;
  d_loss_d_log_std = 0;
  for (Eigen::Index k = 0; k < batch; ++k) {
    const Scalar u = actions(0, k), mean = means(0, k), advantage = advantages(0, k);
    const Scalar log_probability = Policy::logProbability(u, mean, log_std);
    const Scalar ratio = std::exp(log_probability - old_log_probabilities(0, k));
    const Scalar clipped_ratio = std::clamp(ratio, Scalar(1) - c, Scalar(1) + c);
    const Scalar surrogate = ratio * advantage;
    const Scalar clipped_surrogate = clipped_ratio * advantage;
    surrogate_sum += std::min(surrogate, clipped_surrogate);
    statistics.mean_ratio += ratio;
    if (std::abs(ratio - Scalar(1)) > c) statistics.clip_fraction += 1;

    // The clipped term is the minimum and flat in p_k exactly when p_k left
    // [1-c, 1+c] on the side the advantage pushes it: no gradient then.
    const bool clip_binds = clipped_surrogate < surrogate;
    const Scalar d_objective_d_log_probability =
        clip_binds ? Scalar(0) : surrogate / static_cast<Scalar>(batch);  // d(p A)/d log p = p A
    const Scalar d_log_probability_d_mean = (u - mean) * inverse_variance;
    const Scalar d_log_probability_d_log_std = (u - mean) * (u - mean) * inverse_variance - 1;
    d_loss_d_means(0, k) = -d_objective_d_log_probability * d_log_probability_d_mean;
    d_loss_d_log_std -= d_objective_d_log_probability * d_log_probability_d_log_std;
  }
  statistics.entropy = Policy::entropy(log_std);
  statistics.objective = surrogate_sum / static_cast<Scalar>(batch) + mu * statistics.entropy;
  statistics.mean_ratio /= static_cast<Scalar>(batch);
  statistics.clip_fraction /= static_cast<Scalar>(batch);
  d_loss_d_log_std -= mu;  // dS/d log_std = 1
  return statistics;
}

}  // namespace ppo_tracking
