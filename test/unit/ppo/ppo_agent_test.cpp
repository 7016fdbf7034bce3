#include "ppo_tracking/ppo/ppo_agent.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ppo_tracking {
namespace {

PpoHyperParameters smallParameters() {
  PpoHyperParameters p;
  p.actor_hidden_sizes = {24, 16};
  p.critic_hidden_sizes = {24, 16};
  p.batch_size = 20;
  p.replay_buffer_size = 200;
  p.seed = 42;
  return p;
}

// Two episodes of 50 steps acted by the agent on made-up arguments.
ReplayBuffer filledBuffer(PpoAgent& agent, Random& random) {
  const int dimension = agent.argumentDimension();
  ReplayBuffer buffer(dimension, agent.hyperParameters().replay_buffer_size);
  Eigen::VectorXf argument(dimension), next(dimension);
  for (int episode = 0; episode < 2; ++episode) {
    for (int i = 0; i < dimension; ++i) argument[i] = float(random.uniform() - 0.5);
    for (int step = 0; step < 50; ++step) {
      const PolicyAction<float> action = agent.act(argument, true, random);
      for (int i = 0; i < dimension; ++i) next[i] = argument[i] + 0.01f * (action.action - 20);
      const float reward = -float(std::pow(next[0], 2));
      buffer.add(argument, action.action, reward, next, action.log_probability, episode, step);
      argument = next;
    }
  }
  return buffer;
}

TEST(PpoAgentTest, StartsWithThePaperPolicyAndATargetEqualToTheCritic) {
  PpoAgent agent(4, smallParameters());
  EXPECT_FLOAT_EQ(std::exp(agent.policy().logStd()), 10.0f);
  const Mlp<float>& actor = agent.policy().meanNetwork();
  EXPECT_EQ(actor.bias(actor.shape().layers() - 1)(0), 20.0f);
  EXPECT_EQ(agent.targetCritic().parameters(), agent.critic().parameters());
  Random random(1);
  const Eigen::Vector4f argument(0.1f, -0.2f, 0.05f, 0.0f);
  const PolicyAction<float> mean_action = agent.act(argument, false, random);
  EXPECT_EQ(mean_action.action, mean_action.mean);
  EXPECT_NEAR(mean_action.mean, 20.0f, 2.0f);
  EXPECT_LE(agent.value(argument), 0.0f);
}

TEST(PpoAgentTest, TargetCriticMovesByTauTowardTheCriticEverySecondEpoch) {
  PpoAgent agent(3, smallParameters());
  // A -relu head whose pre-activation is negative on every sample has no
  // gradient; lift it so the critic certainly learns here.
  Mlp<float>& critic_network = agent.critic();
  critic_network.bias(critic_network.shape().layers() - 1)(0) = 1.0f;
  agent.targetCritic() = critic_network;
  Random random(7);
  const ReplayBuffer buffer = filledBuffer(agent, random);
  const Eigen::VectorXf initial_target = agent.targetCritic().parameters();

  agent.update(buffer, random);
  EXPECT_EQ(agent.targetCritic().parameters(), initial_target) << "moved after epoch 1";
  EXPECT_NE(agent.critic().parameters(), initial_target);

  agent.update(buffer, random);
  const Eigen::VectorXf& critic = agent.critic().parameters();
  const Eigen::VectorXf& target = agent.targetCritic().parameters();
  const Eigen::VectorXf expected = 0.999f * initial_target + 0.001f * critic;
  EXPECT_LE((target - expected).cwiseAbs().maxCoeff(),
            1e-7f * initial_target.cwiseAbs().maxCoeff());
  EXPECT_GT((target - initial_target).cwiseAbs().maxCoeff(), 0.0f) << "soft update must move it";

  const Eigen::VectorXf after_two = target;
  agent.update(buffer, random);
  EXPECT_EQ(agent.targetCritic().parameters(), after_two) << "moved after epoch 3";
  agent.update(buffer, random);
  EXPECT_NE(agent.targetCritic().parameters(), after_two);
  EXPECT_EQ(agent.epochs(), 4);
}

TEST(PpoAgentTest, SameSeedGivesBitwiseEqualTraining) {
  for (double lambda : {0.0, 0.9}) {
    PpoHyperParameters parameters = smallParameters();
    parameters.gae_lambda = lambda;
    PpoAgent first(5, parameters), second(5, parameters);
    Random random_first(99), random_second(99);
    const ReplayBuffer buffer_first = filledBuffer(first, random_first);
    const ReplayBuffer buffer_second = filledBuffer(second, random_second);
    for (int epoch = 0; epoch < 5; ++epoch) {
      const PpoDiagnostics a = first.update(buffer_first, random_first);
      const PpoDiagnostics b = second.update(buffer_second, random_second);
      EXPECT_EQ(a.critic_loss, b.critic_loss);
      EXPECT_EQ(a.actor_objective, b.actor_objective);
    }
    EXPECT_EQ(first.policy().meanNetwork().parameters(),
              second.policy().meanNetwork().parameters());
    EXPECT_EQ(first.policy().logStd(), second.policy().logStd());
    EXPECT_EQ(first.critic().parameters(), second.critic().parameters());
    EXPECT_EQ(first.targetCritic().parameters(), second.targetCritic().parameters());
  }
}

TEST(PpoAgentTest, FirstEpochSeesTheActingPolicyAndReportsFiniteDiagnostics) {
  PpoAgent agent(3, smallParameters());
  Random random(11);
  const ReplayBuffer buffer = filledBuffer(agent, random);
  const PpoDiagnostics diagnostics = agent.update(buffer, random);
  EXPECT_NEAR(diagnostics.mean_ratio, 1.0, 1e-5);  // the policy has not moved yet
  EXPECT_EQ(diagnostics.clip_fraction, 0.0);
  EXPECT_NEAR(diagnostics.entropy, 0.5 * std::log(2 * M_PI * M_E * 100.0), 1e-5);
  EXPECT_TRUE(std::isfinite(diagnostics.critic_loss));
  EXPECT_TRUE(std::isfinite(diagnostics.actor_objective));
  EXPECT_NE(agent.policy().logStd(), float(std::log(10.0)));  // log std is trained
}

}  // namespace
}  // namespace ppo_tracking

namespace ppo_tracking {
namespace {

TEST(PpoAgentTest, SavedStateResumesBitwise) {
  const PpoHyperParameters parameters = smallParameters();
  PpoAgent original(3, parameters);
  Random random(21);
  const ReplayBuffer buffer = filledBuffer(original, random);
  for (int epoch = 0; epoch < 3; ++epoch) original.update(buffer, random);

  BinaryWriter out;
  original.saveState(out);
  buffer.saveState(out);
  const char magic[9] = "TESTSTAT";
  BinaryReader in(out.frame(magic, 1), magic, 1, "test state");
  PpoAgent resumed(3, parameters);
  ReplayBuffer resumed_buffer(3, parameters.replay_buffer_size);
  resumed.loadState(in);
  resumed_buffer.loadState(in);
  in.expectEnd();

  Random random_resumed = Random::fromState(random.state());
  for (int epoch = 0; epoch < 3; ++epoch) {
    original.update(buffer, random);
    resumed.update(resumed_buffer, random_resumed);
  }
  EXPECT_EQ(resumed.epochs(), 6);
  EXPECT_EQ(original.policy().meanNetwork().parameters(),
            resumed.policy().meanNetwork().parameters());
  EXPECT_EQ(original.policy().logStd(), resumed.policy().logStd());
  EXPECT_EQ(original.critic().parameters(), resumed.critic().parameters());
  EXPECT_EQ(original.targetCritic().parameters(), resumed.targetCritic().parameters());
}

}  // namespace
}  // namespace ppo_tracking
