#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "ppo_tracking/ppo/activation.hpp"

namespace ppo_tracking {

// Layer sizes and activations of a fully connected network.
struct MlpShape {
  std::vector<int> sizes;               // inputs, hidden sizes..., outputs
  std::vector<Activation> activations;  // one per layer: sizes.size() - 1

  // tanh on every hidden layer, `head` on the output layer.
  static MlpShape tanhHidden(int inputs, const std::vector<int>& hidden, int outputs,
                             Activation head);

  int layers() const { return static_cast<int>(activations.size()); }
  int inputs() const { return sizes.front(); }
  int outputs() const { return sizes.back(); }
  int layerInputs(int layer) const { return sizes[layer]; }
  int layerOutputs(int layer) const { return sizes[layer + 1]; }

  // Offsets into the flat parameter buffer: each layer holds its weight
  // (outputs x inputs, column-major), then its bias.
  Eigen::Index weightOffset(int layer) const;
  Eigen::Index biasOffset(int layer) const;
  Eigen::Index parameterCount() const;

  // Throws std::invalid_argument unless sizes and activations fit together.
  void validate() const;
  // "5-400-300-1 (tanh, tanh, relu)"
  std::string describe() const;

  bool operator==(const MlpShape& other) const {
    return sizes == other.sizes && activations == other.activations;
  }
  bool operator!=(const MlpShape& other) const { return !(*this == other); }
};

}  // namespace ppo_tracking
