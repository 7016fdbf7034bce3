#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "ppo_tracking/io/binary_archive.hpp"
#include "ppo_tracking/random.hpp"

namespace ppo_tracking {

// A training batch of L transitions, preallocated once and refilled by
// ReplayBuffer each epoch. Arguments and next arguments sit side by side in
// one matrix so a network can evaluate both in one pass.
struct ReplayBatch {
  ReplayBatch(int argument_dimension, int size);

  int size() const { return static_cast<int>(actions.cols()); }
  auto states() const { return arguments.leftCols(size()); }
  auto nextStates() const { return arguments.rightCols(size()); }

  Eigen::MatrixXf arguments;            // d x 2L: [s_1 .. s_L | s'_1 .. s'_L]
  Eigen::MatrixXf actions;              // 1 x L, as sampled when acting
  Eigen::MatrixXf rewards;              // 1 x L
  Eigen::MatrixXf log_probabilities;    // 1 x L, log pi_old(u | s) when acting
  std::vector<std::uint8_t> continues;  // entry k+1 is the step after entry k
  std::vector<int> slots;               // buffer slot of each entry
};

// Ring buffer of the latest `capacity` transitions (s, u, r, s', log pi_old),
// each tagged with its episode and step so contiguous runs are recognisable.
class ReplayBuffer {
 public:
  using ConstArgument = Eigen::Ref<const Eigen::VectorXf>;

  ReplayBuffer(int argument_dimension, int capacity);

  int argumentDimension() const { return static_cast<int>(arguments_.rows()); }
  int capacity() const { return static_cast<int>(arguments_.cols()); }
  int size() const { return size_; }

  void add(const ConstArgument& argument, float action, float reward,
           const ConstArgument& next_argument, float log_probability, int episode, int step);

  // Storage slot of the i-th oldest transition, i in [0, size()).
  int slot(int age_rank) const;
  int episode(int slot) const { return episodes_[slot]; }
  int step(int slot) const { return steps_[slot]; }
  float action(int slot) const { return actions_[slot]; }
  float reward(int slot) const { return rewards_[slot]; }
  float logProbability(int slot) const { return log_probabilities_[slot]; }
  auto argument(int slot) const { return arguments_.col(slot); }
  auto nextArgument(int slot) const { return next_arguments_.col(slot); }

  // L transitions drawn uniformly with replacement (indices by uniformInt).
  void sampleUniform(Random& random, ReplayBatch& batch) const;
  // L consecutive transitions in time order from a uniformly drawn start;
  // needs size() >= L.
  void sampleWindow(Random& random, ReplayBatch& batch) const;

  // Contents, for checkpoints; loadState needs a buffer of the same
  // dimension and capacity.
  void saveState(BinaryWriter& out) const;
  void loadState(BinaryReader& in);

 private:
  void fillBatch(ReplayBatch& batch) const;  // from batch.slots

  Eigen::MatrixXf arguments_;
  Eigen::MatrixXf next_arguments_;
  std::vector<float> actions_, rewards_, log_probabilities_;
  std::vector<int> episodes_, steps_;
  int next_slot_ = 0;
  int size_ = 0;
};

}  // namespace ppo_tracking
