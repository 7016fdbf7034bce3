#include <gtest/gtest.h>

#include <cmath>

#include "ppo_tracking/plant/drive_train.hpp"
#include "ppo_tracking/plant/reward.hpp"

namespace ppo_tracking {
namespace {

const DriveTrainParameters kPlant{};

// Closed-form solution of the ODE for a constant clutch torque over time t.
DriveTrainState<double> closedForm(const DriveTrainState<double>& x0, double clutch, double t) {
  const double decay = std::exp(-kPlant.output_damping * t / kPlant.output_inertia);
  return {x0.input_speed + (kPlant.input_torque - clutch) / kPlant.input_inertia * t,
          x0.output_speed * decay +
              kPlant.transmission_ratio * clutch / kPlant.output_damping * (1.0 - decay),
          clutch};
}

TEST(DriveTrain, OneStepMatchesClosedFormSolution) {
  const DriveTrain<double> plant(kPlant, {});
  const auto x0 = plant.initialState(209.0);
  const auto x1 = plant.step(x0, 35.0);
  const auto exact = closedForm(x0, 35.0, kPlant.time_step);
  EXPECT_NEAR(x1.input_speed, exact.input_speed, 1e-12);
  EXPECT_NEAR(x1.output_speed, exact.output_speed, 1e-12);
}

TEST(DriveTrain, ManyStepsMatchClosedFormSolution) {
  const DriveTrain<double> plant(kPlant, {});
  auto x = plant.initialState(209.0);
  const auto x0 = x;
  for (int k = 0; k < 500; ++k) x = plant.step(x, 12.5);
  const auto exact = closedForm(x0, 12.5, 500 * kPlant.time_step);
  EXPECT_NEAR(x.input_speed, exact.input_speed, 1e-9);
  EXPECT_NEAR(x.output_speed, exact.output_speed, 1e-9);
}

TEST(DriveTrain, InitialStateHasConfiguredSlipForEveryOffset) {
  const DriveTrain<double> plant(kPlant, {});
  for (const double offset : {109.0, 209.0, 509.0})
    EXPECT_NEAR(plant.slip(plant.initialState(offset)), kPlant.initial_slip, 1e-12);
  EXPECT_NEAR(plant.initialState(209.0).output_speed, 10.0, 1e-3);
}

TEST(DriveTrain, ClutchTorqueFollowsSignOfSlip) {
  const DriveTrain<double> plant(kPlant, {});
  EXPECT_EQ(plant.clutchTorque({200.0, 10.0, 0.0}, 30.0), 30.0);   // slip > 0
  EXPECT_EQ(plant.clutchTorque({100.0, 10.0, 0.0}, 30.0), -30.0);  // slip < 0
  // Zero slip exactly (a product in the state would meet FMA rounding).
  EXPECT_EQ(plant.clutchTorque({0.0, 0.0, 0.0}, 30.0), 0.0);
  EXPECT_EQ(plant.clutchTorque({200.0, 10.0, 0.0}, -5.0), 0.0);  // T_cap clamped at 0
}

TEST(DriveTrain, CapacityLimitClampsRequestedTorque) {
  DriveTrainParameters limited = kPlant;
  limited.capacity_limit = 25.0;
  const DriveTrain<double> plant(limited, {});
  EXPECT_EQ(plant.clutchTorque({200.0, 10.0, 0.0}, 30.0), 25.0);
  EXPECT_EQ(plant.clutchTorque({100.0, 10.0, 0.0}, 30.0), -25.0);
  EXPECT_EQ(plant.clutchTorque({200.0, 10.0, 0.0}, 10.0), 10.0);
}

TEST(DriveTrain, InputTorqueCapacityHoldsInputSpeed) {
  const DriveTrain<double> plant(kPlant, {});
  auto x = plant.initialState(209.0);
  for (int k = 0; k < 100; ++k) x = plant.step(x, plant.clutchTorque(x, kPlant.input_torque));
  EXPECT_NEAR(x.input_speed, 209.0, 1e-10);
}

TEST(DriveTrain, LagMatchesFirstOrderFilterFormula) {
  const LagOptions lag{true, 100.0};
  const DriveTrain<double> plant(kPlant, lag);
  const double a = std::exp(-2.0 * M_PI * 100.0 * kPlant.time_step);
  EXPECT_DOUBLE_EQ(plant.lagCoefficient(), a);
  auto x = plant.initialState(209.0);
  double filtered = kPlant.input_torque;
  for (const double input : {40.0, 40.0, 5.0, 0.0, 25.0}) {
    const auto next = plant.step(x, input);
    // Both branches of the paper's PT1 are this one filter.
    const double rising = (input - filtered) * (1.0 - a) + filtered;
    const double falling = (filtered - input) * a + input;
    filtered = input > filtered ? rising : falling;
    EXPECT_NEAR(next.lagged_torque, filtered, 1e-12);
    EXPECT_NEAR(
        next.input_speed,
        x.input_speed + kPlant.time_step / kPlant.input_inertia * (kPlant.input_torque - filtered),
        1e-12);
    x = next;
  }
}

TEST(DriveTrain, LowerCutoffLagsMore) {
  const DriveTrain<double> slow(kPlant, {true, 5.0});
  auto x = slow.initialState(209.0);
  x = slow.step(x, 40.0);
  EXPECT_GT(x.lagged_torque, 20.0);
  EXPECT_LT(x.lagged_torque, 40.0);
}

TEST(Reward, PenalisesTrackingErrorAndTorqueDeviation) {
  EXPECT_DOUBLE_EQ(trackingReward(210.0, 209.0, 20.0, 0.5, 20.0), -1.0);
  EXPECT_DOUBLE_EQ(trackingReward(209.0, 209.0, 22.0, 0.5, 20.0), -2.0);
  EXPECT_DOUBLE_EQ(trackingReward(211.0, 209.0, 18.0, 0.25, 20.0), -5.0);
}

}  // namespace
}  // namespace ppo_tracking
