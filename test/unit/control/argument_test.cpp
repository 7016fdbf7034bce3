#include <gtest/gtest.h>

#include <cmath>
#include <string>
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

TEST(ArgumentLayout, SlipResidualReplacesOutputSpeedBySlipFromItsOperatingValue) {
  // slip 210 - 10.02 * 12 = 89.76, operating slip 209 - 10.02 * 10 = 108.8
  const double slip = (210.0 - 209.0) - 10.02 * (12.0 - 10.0);
  EXPECT_EQ(build("SPPO0"), (std::vector<double>{slip, 1.0}));
  EXPECT_EQ(build("SPPO3"), (std::vector<double>{slip, 1.0, 2.0, 3.5, 5.0}));
  EXPECT_EQ(ArgumentLayout::parse("sppo3").name(), "SPPO3");
  EXPECT_EQ(ArgumentLayout::parse("SPPO3").dimension(), 5);
}

TEST(ArgumentLayout, SlipResidualIsShiftInvariant) {
  // Shifting w_in and the references by d and w_out by d / theta (the initial
  // states of the offsets experiment) leaves SPPO unchanged, not RPPO.
  const double d = 300.0;
  const DriveTrainState<double> shifted{kState.input_speed + d, kState.output_speed + d / 10.02,
                                        kState.lagged_torque};
  const double shifted_reference[] = {511.0, 512.0, 513.5, 515.0};
  for (const char* name : {"SPPO3", "RPPO3"}) {
    const ArgumentLayout layout = ArgumentLayout::parse(name);
    std::vector<double> a(layout.dimension()), b(layout.dimension());
    layout.build(kState, kHorizon, a.data());
    layout.build(shifted, Horizon{shifted_reference, 4}, b.data());
    if (std::string(name) == "SPPO3") {
      for (int i = 0; i < layout.dimension(); ++i) EXPECT_NEAR(a[i], b[i], 1e-9) << i;
    } else {
      EXPECT_GT(std::abs(a[0] - b[0]), 29.0);
    }
  }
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
  for (const char* bad : {"", "PPO", "GPPO", "RPPO-1", "XPPO1", "GPPO1x", "CPPO1", "SPPO"})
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
