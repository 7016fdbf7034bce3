#include "ppo_tracking/ppo/replay_buffer.hpp"

#include <stdexcept>
#include <string>

namespace ppo_tracking {

ReplayBatch::ReplayBatch(int argument_dimension, int size)
    : arguments(argument_dimension, 2 * size),
      actions(1, size),
      rewards(1, size),
      log_probabilities(1, size),
      continues(size),
      slots(size) {}

ReplayBuffer::ReplayBuffer(int argument_dimension, int capacity)
    : arguments_(argument_dimension, capacity),
      next_arguments_(argument_dimension, capacity),
      actions_(capacity),
      rewards_(capacity),
      log_probabilities_(capacity),
      episodes_(capacity),
      steps_(capacity) {
  if (argument_dimension < 1 || capacity < 1)
    throw std::invalid_argument("replay buffer needs a dimension and a capacity >= 1");
}

void ReplayBuffer::add(const ConstArgument& argument, float action, float reward,
                       const ConstArgument& next_argument, float log_probability, int episode,
                       int step) {
  if (argument.size() != argumentDimension() || next_argument.size() != argumentDimension())
    throw std::invalid_argument("replay buffer holds arguments of dimension " +
                                std::to_string(argumentDimension()) + ", got " +
                                std::to_string(argument.size()));
  const int slot = next_slot_;
  arguments_.col(slot) = argument;
  next_arguments_.col(slot) = next_argument;
  actions_[slot] = action;
  rewards_[slot] = reward;
  log_probabilities_[slot] = log_probability;
  episodes_[slot] = episode;
  steps_[slot] = step;
  next_slot_ = (next_slot_ + 1) % capacity();
  if (size_ < capacity()) ++size_;
}

int ReplayBuffer::slot(int age_rank) const {
  return size_ < capacity() ? age_rank : (next_slot_ + age_rank) % capacity();
}

void ReplayBuffer::sampleUniform(Random& random, ReplayBatch& batch) const {
  if (size_ == 0) throw std::logic_error("cannot sample an empty replay buffer");
  for (int& slot : batch.slots) slot = random.uniformInt(0, size_ - 1);
  fillBatch(batch);
}

void ReplayBuffer::sampleWindow(Random& random, ReplayBatch& batch) const {
  const int length = batch.size();
  if (size_ < length)
    throw std::logic_error("a window of " + std::to_string(length) + " transitions needs as many " +
                           "in the replay buffer, it holds " + std::to_string(size_));
  const int start = random.uniformInt(0, size_ - length);
  for (int k = 0; k < length; ++k) batch.slots[k] = slot(start + k);
  fillBatch(batch);
}

void ReplayBuffer::saveState(BinaryWriter& out) const {
  out.put<std::int32_t>(argumentDimension());
  out.put<std::int32_t>(capacity());
  out.put<std::int32_t>(size_);
  out.put<std::int32_t>(next_slot_);
  out.putArray(arguments_.data(), arguments_.size());
  out.putArray(next_arguments_.data(), next_arguments_.size());
  out.putVector(actions_);
  out.putVector(rewards_);
  out.putVector(log_probabilities_);
  out.putVector(episodes_);
  out.putVector(steps_);
}

void ReplayBuffer::loadState(BinaryReader& in) {
  const auto dimension = in.get<std::int32_t>();
  const auto capacity = in.get<std::int32_t>();
  if (dimension != argumentDimension() || capacity != this->capacity())
    in.fail("replay buffer of dimension " + std::to_string(dimension) + " and capacity " +
            std::to_string(capacity) + ", expected " + std::to_string(argumentDimension()) +
            " and " + std::to_string(this->capacity()));
  const auto size = in.get<std::int32_t>();
  const auto next_slot = in.get<std::int32_t>();
  if (size < 0 || size > capacity || next_slot < 0 || next_slot >= capacity)
    in.fail("replay buffer fill state out of range");
  size_ = size;
  next_slot_ = next_slot;
  in.getArray(arguments_.data(), arguments_.size(), "replay arguments");
  in.getArray(next_arguments_.data(), next_arguments_.size(), "replay next arguments");
  in.getArray(actions_.data(), actions_.size(), "replay actions");
  in.getArray(rewards_.data(), rewards_.size(), "replay rewards");
  in.getArray(log_probabilities_.data(), log_probabilities_.size(), "replay log-probabilities");
  in.getArray(episodes_.data(), episodes_.size(), "replay episodes");
  in.getArray(steps_.data(), steps_.size(), "replay steps");
}

void ReplayBuffer::fillBatch(ReplayBatch& batch) const {
  const int length = batch.size();
  if (batch.arguments.rows() != argumentDimension())
    throw std::invalid_argument("batch dimension does not match the replay buffer");
  for (int k = 0; k < length; ++k) {
    const int slot = batch.slots[k];
    batch.arguments.col(k) = arguments_.col(slot);
    batch.arguments.col(length + k) = next_arguments_.col(slot);
    batch.actions(0, k) = actions_[slot];
    batch.rewards(0, k) = rewards_[slot];
    batch.log_probabilities(0, k) = log_probabilities_[slot];
  }
  for (int k = 0; k + 1 < length; ++k) {
    const int here = batch.slots[k], next = batch.slots[k + 1];
    batch.continues[k] = episodes_[next] == episodes_[here] && steps_[next] == steps_[here] + 1;
  }
  batch.continues[length - 1] = 0;
}

}  // namespace ppo_tracking
