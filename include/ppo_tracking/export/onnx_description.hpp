#pragma once

#include <string>

#include "ppo_tracking/ppo/weights_file.hpp"

namespace ppo_tracking {

// What the ONNX exporter (src/tools/export_onnx.py, which builds the graph
// with the onnx package's helper API) needs of a policy: the argument's
// entries (argumentRecipe) and the actor's layers as JSON, the parameters as
// raw little-endian float32 in Mlp::parameters() order (the file named by
// "parameters", beside the JSON).
struct OnnxDescription {
  std::string json;
  std::string parameters;
};

// Throws std::invalid_argument for an unknown argument kind.
OnnxDescription describeForOnnx(const PolicyWeights& weights, const std::string& origin,
                                const std::string& parameters_file);

}  // namespace ppo_tracking
