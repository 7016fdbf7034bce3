#include "ppo_tracking/ppo/activation.hpp"

namespace ppo_tracking {

bool isActivation(std::int32_t value) {
  return value >= static_cast<std::int32_t>(Activation::Tanh) &&
         value <= static_cast<std::int32_t>(Activation::Linear);
}

std::string activationName(Activation activation) {
  switch (activation) {
    case Activation::Tanh:
      return "tanh";
    case Activation::Relu:
      return "relu";
    case Activation::NegativeRelu:
      return "-relu";
    case Activation::Linear:
      return "linear";
  }
  return "activation " + std::to_string(static_cast<std::int32_t>(activation));
}

}  // namespace ppo_tracking
