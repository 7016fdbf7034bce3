#pragma once

#include <Eigen/Core>

#include "ppo_tracking/ppo/adam.hpp"
#include "ppo_tracking/ppo/gaussian_policy.hpp"
#include "ppo_tracking/ppo/mlp.hpp"
#include "ppo_tracking/ppo/ppo_hyper_parameters.hpp"
#include "ppo_tracking/ppo/replay_buffer.hpp"
#include "ppo_tracking/random.hpp"

namespace ppo_tracking {

struct PpoDiagnostics {
  double critic_loss = 0;      // C before the critic step
  double actor_objective = 0;  // J before the actor step
  double mean_ratio = 0;       // mean p_k
  double clip_fraction = 0;    // share of |p_k - 1| > c
  double entropy = 0;          // S of the policy before the actor step
};

// Algorithm 1 of the paper: actor (Gaussian policy), critic, target critic,
// their optimisers and every scratch buffer of an epoch, allocated once.
class PpoAgent {
 public:
  using Argument = Eigen::Ref<const Eigen::VectorXf>;

  PpoAgent(int argument_dimension, const PpoHyperParameters& parameters);

  // Action for one argument: sampled (explore) or the mean.
  PolicyAction<float> act(const Argument& argument, bool explore, Random& random);
  float value(const Argument& argument);

  // One epoch: sample a batch, critic step, advantages from the updated
  // critic, actor step, and every m-th epoch the target critic's soft update.
  PpoDiagnostics update(const ReplayBuffer& buffer, Random& random);

  int argumentDimension() const { return argument_dimension_; }
  long epochs() const { return epochs_; }
  const PpoHyperParameters& hyperParameters() const { return parameters_; }

  GaussianPolicy<float>& policy() { return policy_; }
  const GaussianPolicy<float>& policy() const { return policy_; }
  Mlp<float>& critic() { return critic_; }
  const Mlp<float>& critic() const { return critic_; }
  Mlp<float>& targetCritic() { return target_critic_; }
  const Mlp<float>& targetCritic() const { return target_critic_; }

  // What the last epoch computed (laid out like the parameters they belong
  // to) and the optimisers' moments: compared with autograd by the tests.
  const Eigen::VectorXf& criticGradient() const { return critic_gradient_; }
  const Eigen::VectorXf& actorGradient() const { return actor_gradient_; }
  float logStdGradient() const { return log_std_gradient_; }
  const Adam<float>& actorOptimiser() const { return actor_optimiser_; }  // actor, then log std
  const Adam<float>& criticOptimiser() const { return critic_optimiser_; }

  // Networks, optimiser moments and epoch count, for checkpoints (a resumed
  // run continues bitwise); loadState needs an agent of the same shapes.
  void saveState(BinaryWriter& out) const;
  void loadState(BinaryReader& in);

 private:
  void updateCritic(PpoDiagnostics& diagnostics);
  void estimateAdvantages();
  void updateActor(PpoDiagnostics& diagnostics);
  void softUpdateTargetCritic();

  int argument_dimension_;
  PpoHyperParameters parameters_;
  GaussianPolicy<float> policy_;
  Mlp<float> critic_;
  Mlp<float> target_critic_;
  Adam<float> actor_optimiser_;  // mean network and log std
  Adam<float> critic_optimiser_;
  long epochs_ = 0;  // h

  // Scratch of one epoch.
  ReplayBatch batch_;
  MlpTape<float> critic_tape_;       // V(s) for the critic step
  MlpTape<float> target_tape_;       // V'(s')
  MlpTape<float> critic_pair_tape_;  // updated V on [s | s']
  MlpTape<float> actor_tape_;
  MlpTape<float> single_critic_tape_;  // value()
  Eigen::MatrixXf td_targets_, d_values_, td_errors_, advantages_, d_means_;
  Eigen::VectorXf critic_gradient_, actor_gradient_;
  float log_std_gradient_ = 0;
};

}  // namespace ppo_tracking
