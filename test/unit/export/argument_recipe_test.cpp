#include <gtest/gtest.h>

#include <vector>

#include "ppo_tracking/export/argument_recipe.hpp"
#include "ppo_tracking/random.hpp"

namespace ppo_tracking {
namespace {

double valueOf(const ArgumentTerm& term, const DriveTrainState<double>& state,
               const Horizon& horizon) {
  switch (term.source) {
    case ArgumentTerm::Source::OutputSpeed:
      return state.output_speed;
    case ArgumentTerm::Source::InputSpeed:
      return state.input_speed;
    case ArgumentTerm::Source::Reference:
      return horizon[term.reference_index];
    case ArgumentTerm::Source::Constant:
      return term.constant;
  }
  return 0.0;
}

// The exporters' recipe, evaluated as the generated code does, is bitwise
// ArgumentLayout::build for every layout.
TEST(ArgumentRecipe, IsBitwiseTheArgumentThePackageBuilds) {
  Random random(7);
  for (const char* name : {"CPPO", "GPPO0", "GPPO1", "GPPO3", "RPPO0", "RPPO1", "RPPO3", "RPPO9"}) {
    const ArgumentLayout layout = ArgumentLayout::parse(name, {209.5, 10.25});
    const std::vector<ArgumentEntry> recipe = argumentRecipe(layout);
    ASSERT_EQ(static_cast<int>(recipe.size()), layout.dimension()) << name;
    for (int trial = 0; trial < 200; ++trial) {
      const DriveTrainState<double> state{150.0 + 100.0 * random.uniform(), 20.0 * random.uniform(),
                                          20.0};
      std::vector<double> values(layout.horizon() + 1);
      for (double& value : values) value = 150.0 + 100.0 * random.uniform();
      const Horizon horizon{values.data(), static_cast<int>(values.size())};
      std::vector<float> built(layout.dimension());
      layout.build(state, horizon, built.data());
      for (std::size_t i = 0; i < recipe.size(); ++i)
        EXPECT_EQ(static_cast<float>(valueOf(recipe[i].minuend, state, horizon) -
                                     valueOf(recipe[i].subtrahend, state, horizon)),
                  built[i])
            << name << " entry " << i;
    }
  }
}

}  // namespace
}  // namespace ppo_tracking
