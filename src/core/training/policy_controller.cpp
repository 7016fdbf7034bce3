#include "ppo_tracking/training/policy_controller.hpp"

namespace ppo_tracking {

PolicyController::PolicyController(ArgumentLayout layout, GaussianPolicy<float> policy)
    : layout_(layout), policy_(std::move(policy)), argument_(layout.dimension()) {}

double PolicyController::capacityTorque(const DriveTrainState<double>& state,
                                        const Horizon& horizon) {
  layout_.build(state, horizon, argument_.data());
  last_ = policy_.act(argument_, random_ != nullptr, random_ ? *random_ : idle_);
  return last_.action;
}

PolicyController makePolicyController(const PolicyWeights& weights) {
  GaussianPolicy<float> policy(weights.actor.shape(), weights.log_std);
  policy.meanNetwork().parameters() = weights.actor.parameters();
  return PolicyController(ArgumentLayout(weights.argument_kind, weights.horizon, weights.centring),
                          std::move(policy));
}

PolicyController loadPolicyController(const std::string& path) {
  return makePolicyController(readWeightsFile(path));
}

}  // namespace ppo_tracking
