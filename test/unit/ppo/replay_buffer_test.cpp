#include "ppo_tracking/ppo/replay_buffer.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace ppo_tracking {
namespace {

// Transition number n: argument (n, -n), action n, reward -n, episode n / 10, step n % 10.
void addNumbered(ReplayBuffer& buffer, int n) {
  const Eigen::Vector2f argument(n, -n), next(n + 1, -n - 1);
  buffer.add(argument, float(n), float(-n), next, 0.5f * n, n / 10, n % 10);
}

TEST(ReplayBufferTest, OverwritesTheOldestTransitionsOnceFull) {
  ReplayBuffer buffer(2, 25);
  for (int n = 0; n < 30; ++n) addNumbered(buffer, n);
  EXPECT_EQ(buffer.size(), 25);
  for (int rank = 0; rank < 25; ++rank) {
    const int slot = buffer.slot(rank);
    EXPECT_EQ(buffer.action(slot), float(5 + rank));  // transitions 5..29 remain, oldest first
    EXPECT_EQ(buffer.argument(slot)[1], float(-(5 + rank)));
    EXPECT_EQ(buffer.nextArgument(slot)[0], float(6 + rank));
  }
}

TEST(ReplayBufferTest, BatchesHoldStatesThenNextStatesAndTheStoredTransition) {
  ReplayBuffer buffer(2, 100);
  for (int n = 0; n < 40; ++n) addNumbered(buffer, n);
  ReplayBatch batch(2, 16);
  Random random(3);
  buffer.sampleUniform(random, batch);
  EXPECT_EQ(batch.arguments.rows(), 2);
  EXPECT_EQ(batch.arguments.cols(), 32);
  EXPECT_EQ(batch.states().cols(), 16);
  for (int k = 0; k < 16; ++k) {
    const float n = batch.actions(0, k);
    EXPECT_EQ(batch.states()(0, k), n);
    EXPECT_EQ(batch.nextStates()(0, k), n + 1);
    EXPECT_EQ(batch.rewards(0, k), -n);
    EXPECT_EQ(batch.log_probabilities(0, k), 0.5f * n);
  }
}

TEST(ReplayBufferTest, UniformSamplingCoversTheBufferEvenly) {
  const int capacity = 200, draws_per_slot = 100;
  ReplayBuffer buffer(2, capacity);
  for (int n = 0; n < capacity + 50; ++n) addNumbered(buffer, n);
  ReplayBatch batch(2, 100);
  Random random(17);
  std::vector<int> counts(capacity, 0);
  for (int epoch = 0; epoch < capacity * draws_per_slot / 100; ++epoch) {
    buffer.sampleUniform(random, batch);
    for (int slot : batch.slots) ++counts[slot];
  }
  // Chi-square with 199 degrees of freedom: mean 199, sd 20; 320 is six sd out.
  double chi_square = 0;
  for (int count : counts) chi_square += std::pow(count - draws_per_slot, 2) / draws_per_slot;
  EXPECT_LT(chi_square, 320.0);
  for (int count : counts) EXPECT_GT(count, 0);
}

TEST(ReplayBufferTest, WindowsAreContiguousInTimeAndMarkEpisodeBoundaries) {
  ReplayBuffer buffer(2, 50);
  for (int n = 0; n < 73; ++n) addNumbered(buffer, n);  // wraps: transitions 23..72 remain
  ReplayBatch batch(2, 20);
  Random random(5);
  for (int trial = 0; trial < 20; ++trial) {
    buffer.sampleWindow(random, batch);
    for (int k = 0; k + 1 < 20; ++k) {
      const float n = batch.actions(0, k);
      EXPECT_EQ(batch.actions(0, k + 1), n + 1);
      EXPECT_EQ(batch.continues[k], (int(n) + 1) % 10 != 0) << n;
    }
    EXPECT_GE(batch.actions(0, 0), 23.0f);
    EXPECT_EQ(batch.continues[19], 0);
  }
  ReplayBatch too_long(2, 51);
  EXPECT_THROW(buffer.sampleWindow(random, too_long), std::logic_error);
}

}  // namespace
}  // namespace ppo_tracking
