#include "ppo_tracking/export/onnx_description.hpp"

#include "../io/json_text.hpp"
#include "ppo_tracking/export/argument_recipe.hpp"

namespace ppo_tracking {

namespace {

nlohmann::ordered_json termJson(const ArgumentTerm& term) {
  switch (term.source) {
    case ArgumentTerm::Source::OutputSpeed:
      return {{"source", "output_speed"}};
    case ArgumentTerm::Source::InputSpeed:
      return {{"source", "input_speed"}};
    case ArgumentTerm::Source::Reference:
      return {{"source", "reference"}, {"index", term.reference_index}};
    case ArgumentTerm::Source::Constant:
      return {{"source", "constant"}, {"value", term.constant}};
  }
  return {};
}

}  // namespace

OnnxDescription describeForOnnx(const PolicyWeights& weights, const std::string& origin,
                                const std::string& parameters_file) {
  const ArgumentLayout argument(weights.argument_kind, weights.horizon, weights.centring);
  const MlpShape& shape = weights.actor.shape();
  nlohmann::ordered_json entries = nlohmann::ordered_json::array();
  for (const ArgumentEntry& entry : argumentRecipe(argument))
    entries.push_back(
        {{"minuend", termJson(entry.minuend)}, {"subtrahend", termJson(entry.subtrahend)}});
  nlohmann::ordered_json layers = nlohmann::ordered_json::array();
  for (int l = 0; l < shape.layers(); ++l)
    layers.push_back({{"inputs", shape.layerInputs(l)},
                      {"outputs", shape.layerOutputs(l)},
                      {"activation", activationName(shape.activations[l])},
                      {"weight_offset", shape.weightOffset(l)},
                      {"bias_offset", shape.biasOffset(l)}});
  const nlohmann::ordered_json description{{"origin", origin},
                                           {"argument", argument.name()},
                                           {"horizon", argument.horizon()},
                                           {"entries", entries},
                                           {"layers", layers},
                                           {"parameters", parameters_file}};
  const auto& parameters = weights.actor.parameters();
  // The host's byte order: little-endian on x86-64 and ARM, as BinaryReader assumes.
  return {jsonText(description),
          std::string(reinterpret_cast<const char*>(parameters.data()),
                      sizeof(float) * static_cast<std::size_t>(parameters.size()))};
}

}  // namespace ppo_tracking
