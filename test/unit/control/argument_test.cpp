#include <gtest/gtest.h>

#include <vector>

#include "ppo_tracking/control/argument.hpp"

namespace ppo_tracking {
namespace {

const DriveTrainState<double> kState{210.0, 12.0, 20.0};
const double kReference[] = {211.0, 212.0, 213.5, 215.0};
const Horizon kHorizon{kReference, 4};

std::vector<double> build(const std::string& name) {
  const ArgumentLayout layout = ArgumentLayout::parse(name);
  std::vector<double> out(layout.dimension());
  layout.build(kState, kHorizon, out.data());
  return out;
}

TEST(ArgumentLayout, CurrentIsStateAndCurrentResiduum) {
  EXPECT_EQ(build("CPPO"), (std::vector<double>{2.0, 1.0, 1.0}));
}

TEST(ArgumentLayout, GlobalAppendsCentredReferences) {
  EXPECT_EQ(build("GPPO0"), (std::vector<double>{2.0, 1.0, 2.0}));
  EXPECT_EQ(build("GPPO1"), (std::vector<double>{2.0, 1.0, 2.0, 3.0}));
  EXPECT_EQ(build("GPPO3"), (std::vector<double>{2.0, 1.0, 2.0, 3.0, 4.5, 6.0}));
}

TEST(ArgumentLayout, ResidualRelatesFutureReferencesToCurrentState) {
  EXPECT_EQ(build("RPPO0"), (std::vector<double>{2.0, 1.0}));
  EXPECT_EQ(build("RPPO1"), (std::vector<double>{2.0, 1.0, 2.0}));
  EXPECT_EQ(build("RPPO3"), (std::vector<double>{2.0, 1.0, 2.0, 3.5, 5.0}));
}

TEST(ArgumentLayout, DimensionsAndNames) {
  EXPECT_EQ(ArgumentLayout::parse("cppo").dimension(), 3);
  EXPECT_EQ(ArgumentLayout::parse("GPPO1").dimension(), 4);
  EXPECT_EQ(ArgumentLayout::parse("GPPO3").dimension(), 6);
  EXPECT_EQ(ArgumentLayout::parse("RPPO1").dimension(), 3);
  EXPECT_EQ(ArgumentLayout::parse("rppo3").dimension(), 5);
  EXPECT_EQ(ArgumentLayout::parse("rppo3").name(), "RPPO3");
  EXPECT_EQ(ArgumentLayout::parse("RPPO3").horizon(), 3);
}

TEST(ArgumentLayout, RejectsMalformedNames) {
  for (const char* bad : {"", "PPO", "GPPO", "RPPO-1", "XPPO1", "GPPO1x", "CPPO1"})
    EXPECT_THROW(ArgumentLayout::parse(bad), std::invalid_argument) << bad;
  EXPECT_THROW(ArgumentLayout(ArgumentKind::Current, 2), std::invalid_argument);
}

TEST(ArgumentLayout, UsesConfiguredCentring) {
  const ArgumentLayout layout(ArgumentKind::Global, 1, {200.0, 0.0});
  float out[4];
  layout.build(kState, kHorizon, out);
  EXPECT_FLOAT_EQ(out[0], 12.0f);
  EXPECT_FLOAT_EQ(out[1], 10.0f);
  EXPECT_FLOAT_EQ(out[3], 12.0f);
}

}  // namespace
}  // namespace ppo_tracking
