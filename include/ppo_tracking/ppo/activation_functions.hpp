#pragma once

#include <Eigen/Core>

#include "ppo_tracking/ppo/activation.hpp"

namespace ppo_tracking {

// In place: z <- act(z).
template <typename Block>
void activate(Activation activation, Block&& z) {
  switch (activation) {
    case Activation::Tanh:
      z.array() = z.array().tanh();
      break;
    case Activation::Relu:
      z = z.cwiseMax(0);
      break;
    case Activation::NegativeRelu:
      z = (-z).cwiseMin(0);  // -relu(z) without producing -0
      break;
    case Activation::Linear:
      break;
  }
}

// In place: delta <- delta * act'(z), with act'(z) recovered from the
// layer's output a = act(z), so the forward pass need not keep z.
template <typename ConstBlock, typename Block>
void multiplyByDerivative(Activation activation, const ConstBlock& a, Block&& delta) {
  using Scalar = typename std::decay_t<Block>::Scalar;
  switch (activation) {
    case Activation::Tanh:
      delta.array() *= Scalar(1) - a.array().square();
      break;
    case Activation::Relu:
      delta = (a.array() > 0).select(delta, Scalar(0));
      break;
    case Activation::NegativeRelu:
      delta = (a.array() < 0).select(-delta, Scalar(0));
      break;
    case Activation::Linear:
      break;
  }
}

}  // namespace ppo_tracking
