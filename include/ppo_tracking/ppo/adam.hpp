#pragma once

#include <initializer_list>

#include <Eigen/Core>

#include "ppo_tracking/io/binary_archive.hpp"

namespace ppo_tracking {

struct AdamSettings {  // PyTorch's defaults
  double learning_rate = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-8;
};

// Adam as torch.optim.Adam computes it (bias-corrected moments, epsilon
// added to the corrected root second moment), minimising: each step moves
// the parameters against the gradient.
template <typename Scalar>
class Adam {
 public:
  // One optimiser may drive several parameter blocks (e.g. network weights
  // and a log standard deviation); their sizes must add up to size().
  struct Segment {
    Scalar* parameters;
    const Scalar* gradient;
    Eigen::Index size;
  };

  Adam(Eigen::Index size, AdamSettings settings);

  Eigen::Index size() const { return first_moment_.size(); }
  long steps() const { return steps_; }
  const AdamSettings& settings() const { return settings_; }

  void step(Scalar* parameters, const Scalar* gradient);
  void step(std::initializer_list<Segment> segments);

  // Bias-uncorrected moments of the last step (zero before the first).
  const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& firstMoment() const { return first_moment_; }
  const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& secondMoment() const { return second_moment_; }

  // Moments and step count, for checkpoints.
  void saveState(BinaryWriter& out) const;
  void loadState(BinaryReader& in);

 private:
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  AdamSettings settings_;
  Vector first_moment_;
  Vector second_moment_;
  long steps_ = 0;
};

extern template class Adam<float>;
extern template class Adam<double>;

}  // namespace ppo_tracking
