#include "ppo_tracking/export/argument_recipe.hpp"

#include <stdexcept>

namespace ppo_tracking {

namespace {

using Source = ArgumentTerm::Source;

ArgumentTerm outputSpeed() { return {Source::OutputSpeed}; }
ArgumentTerm inputSpeed() { return {Source::InputSpeed}; }
ArgumentTerm reference(int j) { return {Source::Reference, j}; }
ArgumentTerm constant(double value) { return {Source::Constant, 0, value}; }

}  // namespace

std::vector<ArgumentEntry> argumentRecipe(const ArgumentLayout& layout) {
  const ArgumentCentring& centring = layout.centring();
  std::vector<ArgumentEntry> entries{{outputSpeed(), constant(centring.output_speed)}};
  switch (layout.kind()) {
    case ArgumentKind::Current:
      entries.push_back({inputSpeed(), constant(centring.input_speed)});
      entries.push_back({reference(0), inputSpeed()});
      return entries;
    case ArgumentKind::Global:
      entries.push_back({inputSpeed(), constant(centring.input_speed)});
      for (int j = 0; j <= layout.horizon(); ++j)
        entries.push_back({reference(j), constant(centring.input_speed)});
      return entries;
    case ArgumentKind::Residual:
      for (int j = 0; j <= layout.horizon(); ++j) entries.push_back({reference(j), inputSpeed()});
      return entries;
    default:
      break;
  }
  throw std::invalid_argument("the policy exporters do not know argument " + layout.name());
}

}  // namespace ppo_tracking
