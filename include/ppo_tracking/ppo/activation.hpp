#pragma once

#include <cstdint>
#include <string>

namespace ppo_tracking {

// Activation of one network layer. The integer values are stored in weights
// files: never renumber.
enum class Activation : std::int32_t {
  Tanh = 0,
  Relu = 1,
  NegativeRelu = 2,  // -relu(z): the critic's head, values are never positive
  Linear = 3,
};

bool isActivation(std::int32_t value);
std::string activationName(Activation activation);

}  // namespace ppo_tracking
