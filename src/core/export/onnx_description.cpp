#include "ppo_tracking/export/onnx_description.hpp"

#include "ppo_tracking/export/argument_recipe.hpp"
#include "ppo_tracking/io/json_writer.hpp"

namespace ppo_tracking {

namespace {

void writeTerm(JsonWriter& out, const ArgumentTerm& term) {
  out.beginObject().key("source");
  switch (term.source) {
    case ArgumentTerm::Source::OutputSpeed:
      out.value("output_speed");
      break;
    case ArgumentTerm::Source::InputSpeed:
      out.value("input_speed");
      break;
    case ArgumentTerm::Source::Reference:
      out.value("reference").key("index").value(term.reference_index);
      break;
    case ArgumentTerm::Source::Constant:
      out.value("constant").key("value").value(term.constant);
      break;
  }
  out.endObject();
}

}  // namespace

OnnxDescription describeForOnnx(const PolicyWeights& weights, const std::string& origin,
                                const std::string& parameters_file) {
  const ArgumentLayout argument(weights.argument_kind, weights.horizon, weights.centring);
  const MlpShape& shape = weights.actor.shape();
  JsonWriter out;
  out.beginObject()
      .key("origin")
      .value(origin)
      .key("argument")
      .value(argument.name())
      .key("horizon")
      .value(argument.horizon())
      .key("entries")
      .beginArray();
  for (const ArgumentEntry& entry : argumentRecipe(argument)) {
    out.beginObject().key("minuend");
    writeTerm(out, entry.minuend);
    out.key("subtrahend");
    writeTerm(out, entry.subtrahend);
    out.endObject();
  }
  out.endArray().key("layers").beginArray();
  for (int l = 0; l < shape.layers(); ++l)
    out.beginObject()
        .key("inputs")
        .value(shape.layerInputs(l))
        .key("outputs")
        .value(shape.layerOutputs(l))
        .key("activation")
        .value(activationName(shape.activations[l]))
        .key("weight_offset")
        .value(static_cast<long>(shape.weightOffset(l)))
        .key("bias_offset")
        .value(static_cast<long>(shape.biasOffset(l)))
        .endObject();
  out.endArray().key("parameters").value(parameters_file).endObject();
  const auto& parameters = weights.actor.parameters();
  // The host's byte order: little-endian on x86-64 and ARM, as BinaryReader assumes.
  return {out.str(), std::string(reinterpret_cast<const char*>(parameters.data()),
                                 sizeof(float) * static_cast<std::size_t>(parameters.size()))};
}

}  // namespace ppo_tracking
