#pragma once

#include <cmath>
#include <utility>

#include <Eigen/Core>

#include "ppo_tracking/ppo/mlp.hpp"
#include "ppo_tracking/random.hpp"

namespace ppo_tracking {

template <typename Scalar>
struct PolicyAction {
  Scalar action;           // sampled (explore) or the mean; may be negative
  Scalar log_probability;  // log pi(action | argument) under the current policy
  Scalar mean;
};

// pi(u | s) = N(u; mean(s), sigma^2): the mean from a network, sigma from
// one learnable log standard deviation shared by every argument.
template <typename Scalar>
class GaussianPolicy {
 public:
  GaussianPolicy(MlpShape mean_shape, Scalar initial_log_std)
      : mean_(std::move(mean_shape)), log_std_(initial_log_std), tape_(mean_.shape(), 1) {}

  Mlp<Scalar>& meanNetwork() { return mean_; }
  const Mlp<Scalar>& meanNetwork() const { return mean_; }
  Scalar& logStd() { return log_std_; }
  Scalar logStd() const { return log_std_; }

  static Scalar logProbability(Scalar action, Scalar mean, Scalar log_std) {
    const Scalar z = (action - mean) * std::exp(-log_std);
    return Scalar(-0.5) * z * z - log_std - Scalar(0.5 * std::log(2.0 * M_PI));
  }
  // 0.5 log(2 pi e sigma^2); the same for every argument.
  static Scalar entropy(Scalar log_std) {
    return Scalar(0.5 * std::log(2.0 * M_PI * M_E)) + log_std;
  }

  // explore: mean + sigma * Random::normal(); otherwise the mean.
  PolicyAction<Scalar> act(
      const Eigen::Ref<const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>>& argument, bool explore,
      Random& random) {
    const Scalar mean = mean_.forward(argument, tape_)(0, 0);
    const Scalar action =
        explore ? mean + std::exp(log_std_) * static_cast<Scalar>(random.normal()) : mean;
    return {action, logProbability(action, mean, log_std_), mean};
  }

 private:
  Mlp<Scalar> mean_;
  Scalar log_std_;
  MlpTape<Scalar> tape_;  // one sample
};

}  // namespace ppo_tracking
