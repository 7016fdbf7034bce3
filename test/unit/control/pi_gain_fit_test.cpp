#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "../test_config_dir.hpp"
#include "ppo_tracking/control/pi_gain_fit.hpp"
#include "ppo_tracking/evaluation/evaluation.hpp"
#include "ppo_tracking/plant/drive_train_plant.hpp"

namespace ppo_tracking {
namespace {

// A small training set keeps the test fast; the fit is the same code.
Experiment smallExperiment(const std::string& name, int references) {
  const std::string dir = testing::configDir();
  ExperimentConfig config = loadExperimentConfig(dir + "/experiments/" + name + ".yaml");
  config.training_references = references;
  return Experiment(loadPlantConfig(dir + "/plant.yaml"), config);
}

PiFitConfig coarseGrid() {
  PiFitConfig c;
  c.proportional_points = 11;
  c.integral_points = 11;
  return c;
}

TEST(PiLaw, MatchesItsFormula) {
  PiLaw<double> pi(2.0, 3.0, 20.0, 0.01);
  EXPECT_DOUBLE_EQ(pi.capacityTorque(210.0, 209.0), 20.0 + 2.0 * 1.0 + 3.0 * 0.01 * 1.0);
  EXPECT_DOUBLE_EQ(pi.capacityTorque(211.0, 209.0), 20.0 + 2.0 * 2.0 + 3.0 * 0.01 * 3.0);
  EXPECT_DOUBLE_EQ(pi.capacityTorque(100.0, 209.0), 0.0);  // clamped at T_cap >= 0
  pi.reset();
  EXPECT_DOUBLE_EQ(pi.capacityTorque(209.0, 209.0), 20.0);
}

TEST(PiLaw, ConditionalIntegrationHoldsTheSumWhileClampedAndWindingUp) {
  const PiForm conditional{PiErrorReference::Current, true};
  PiLaw<double> plain(2.0, 3.0, 20.0, 0.01);
  PiLaw<double> held(2.0, 3.0, 20.0, 0.01, conditional);
  // w_in far below the reference: T_cap clamped at 0, the error would wind up.
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(plain.capacityTorque(190.0, 209.0), 0.0);
    EXPECT_EQ(held.capacityTorque(190.0, 209.0), 0.0);
  }
  // Back on the reference: the plain law still carries 5 steps of -19.
  EXPECT_DOUBLE_EQ(plain.capacityTorque(209.0, 209.0), 20.0 + 3.0 * 0.01 * (5 * -19.0));
  EXPECT_DOUBLE_EQ(held.capacityTorque(209.0, 209.0), 20.0);
  // Unclamped, both forms are the same law.
  PiLaw<double> a(2.0, 3.0, 20.0, 0.01);
  PiLaw<double> b(2.0, 3.0, 20.0, 0.01, conditional);
  for (const double w : {210.0, 208.5, 211.0})
    EXPECT_EQ(a.capacityTorque(w, 209.0), b.capacityTorque(w, 209.0));
}

TEST(PiController, NextFormComparesWithTheNextReferenceValue) {
  const double values[] = {209.0, 210.0};
  const Horizon horizon{values, 2};
  const DriveTrainState<double> state{209.5, 10.0, 20.0};
  PiController current({2.0, 0.0}, 20.0, 0.01);
  PiController next({2.0, 0.0, {PiErrorReference::Next, false}}, 20.0, 0.01);
  EXPECT_EQ(current.horizon(), 0);
  EXPECT_EQ(next.horizon(), 1);
  EXPECT_EQ(current.name(), "PI");
  EXPECT_EQ(next.name(), "PI+1");
  EXPECT_DOUBLE_EQ(current.capacityTorque(state, horizon), 20.0 + 2.0 * 0.5);
  EXPECT_DOUBLE_EQ(next.capacityTorque(state, horizon), 20.0 - 2.0 * 0.5);
}

TEST(PiGainFit, ConvergesToAStationaryMinimumFromTheGridOptimum) {
  const Experiment experiment = smallExperiment("smooth", 40);
  const PiGainFit fit(experiment, coarseGrid());
  const PiFitResult result = fit.fit();
  EXPECT_LE(result.cost, result.grid_cost);
  EXPECT_LT(result.gradient_norm, 1e-5 * (1.0 + result.cost));
  const double step = 0.05;
  for (const auto& [dp, di] : {std::pair{step, 0.0}, {-step, 0.0}, {0.0, step}, {0.0, -step}}) {
    const PiGains neighbour{result.gains.proportional + dp, result.gains.integral + di};
    EXPECT_GT(fit.cost(neighbour), result.cost) << dp << " " << di;
  }
}

TEST(PiGainFit, ProportionalGainOnTheScaleOfDeadBeatOnSmoothReferences) {
  // With beta = 0 the dead-beat gain J_in / dT = 20.9 (the paper found 20.88)
  // sets the scale: a unit error in rpm instead of rad/s would move the
  // optimum by a factor 9.55. The optimum lies somewhat above dead-beat,
  // because a feedback gain g = K_P dT / J_in > 1 shrinks the lag error on
  // the spline's rising and falling stretches (ramp error ~ 1/g), and the
  // loop stays stable for g < 2.
  const Experiment experiment = smallExperiment("smooth", 40);
  const PiGainFit fit(experiment, coarseGrid());
  const PiFitResult result = fit.fit();
  const double dead_beat = 0.209 / 0.01;
  EXPECT_GT(result.gains.proportional, dead_beat);
  EXPECT_LT(result.gains.proportional, 1.5 * dead_beat);
  EXPECT_LT(result.cost, fit.cost({20.88, 11.08}));
}

TEST(PiGainFit, AutomaticGradientMatchesFiniteDifferences) {
  const Experiment experiment = smallExperiment("discontinuities", 5);
  const PiGainFit fit(experiment, coarseGrid());
  const PiGains at{15.0, 4.0};
  const std::vector<double> g = fit.gradient(at);
  const double h = 1e-5;
  const double dp = (fit.cost({at.proportional + h, at.integral}) -
                     fit.cost({at.proportional - h, at.integral})) /
                    (2 * h);
  const double di = (fit.cost({at.proportional, at.integral + h}) -
                     fit.cost({at.proportional, at.integral - h})) /
                    (2 * h);
  EXPECT_NEAR(g[0], dp, 1e-5 * (1.0 + std::abs(dp)));
  EXPECT_NEAR(g[1], di, 1e-5 * (1.0 + std::abs(di)));
}

TEST(PiGainFit, CostEqualsNegativeMeanEpisodicRewardOfThePiController) {
  const Experiment experiment = smallExperiment("offsets", 10);
  const PiGainFit fit(experiment, coarseGrid());
  const PiGains gains{20.88, 11.08};
  PiController pi(gains, 20.0, 0.01);
  const RewardStatistics s =
      rewardStatistics(scoreController(experiment, pi, experiment.trainingReferences()));
  EXPECT_NEAR(fit.cost(gains), -s.mean, 1e-12);
  const PiForm next{PiErrorReference::Next, false};
  const PiGainFit next_fit(experiment, coarseGrid(), next);
  PiController pi_next({20.88, 11.08, next}, 20.0, 0.01);
  const RewardStatistics n =
      rewardStatistics(scoreController(experiment, pi_next, experiment.trainingReferences()));
  EXPECT_NEAR(next_fit.cost(gains), -n.mean, 1e-12);
  EXPECT_LT(next_fit.cost(gains), fit.cost(gains));  // the next value is the one the reward sees
}

TEST(PiGainFit, NextFormFitsThePapersGainAndTheBoundKeepsTheIntegralNonNegative) {
  // The causal fit finds K_I < 0 on discontinuities (PROTOCOL.md); with the
  // bound the integral gain stays at 0, K_P is refined there, and the cost
  // is no lower than the unconstrained optimum's.
  const Experiment experiment = smallExperiment("discontinuities", 20);
  const PiFitResult free = PiGainFit(experiment, coarseGrid()).fit();
  ASSERT_LT(free.gains.integral, 0.0);
  PiFitConfig bounded = coarseGrid();
  bounded.nonnegative_integral = true;
  const PiFitResult on_bound = PiGainFit(experiment, bounded).fit();
  EXPECT_TRUE(on_bound.on_bound);
  EXPECT_EQ(on_bound.gains.integral, 0.0);
  EXPECT_GE(on_bound.cost, free.cost);
  EXPECT_LT(on_bound.gradient_norm, 1e-5 * (1.0 + on_bound.cost));
  EXPECT_GE(on_bound.gradient[1], 0.0);

  const PiFitResult next =
      PiGainFit(experiment, coarseGrid(), {PiErrorReference::Next, false}).fit();
  EXPECT_EQ(next.gains.form.error_reference, PiErrorReference::Next);
  EXPECT_NEAR(next.gains.proportional, 18.53, 0.5);  // the paper's gain on discontinuities
  EXPECT_LT(next.cost, free.cost);
}

TEST(PiGainFit, TheThreadCountDoesNotChangeTheFit) {
  // The compliant plant's cost is simulated, with measurement noise; the
  // rigid plant's has exact gradients. 7 threads share 5x4 points unevenly.
  for (const char* name : {"compliant_discontinuities", "discontinuities"}) {
    const Experiment experiment = smallExperiment(name, 3);
    PiFitConfig grid;
    grid.proportional_points = 5;
    grid.integral_points = 4;
    grid.max_iterations = 20;
    const PiGainFit fit(experiment, grid);
    const PiFitResult serial = fit.fit(1);
    for (const int threads : {2, 7}) {
      const PiFitResult parallel = fit.fit(threads);
      EXPECT_EQ(parallel.grid_gains.proportional, serial.grid_gains.proportional) << name;
      EXPECT_EQ(parallel.grid_gains.integral, serial.grid_gains.integral) << name;
      EXPECT_EQ(parallel.grid_cost, serial.grid_cost) << name;
      EXPECT_EQ(parallel.gains.proportional, serial.gains.proportional) << name;
      EXPECT_EQ(parallel.gains.integral, serial.gains.integral) << name;
      EXPECT_EQ(parallel.cost, serial.cost) << name;
    }
    // The grid's best point is its cheapest one.
    EXPECT_EQ(fit.cost(serial.grid_gains), serial.grid_cost) << name;
    for (int i = 0; i < grid.proportional_points; ++i)
      for (int j = 0; j < grid.integral_points; ++j)
        EXPECT_LE(serial.grid_cost, fit.cost({40.0 * i / 4, 40.0 * j / 3})) << name;
    EXPECT_THROW(fit.fit(0), std::invalid_argument);
  }
}

// The rigid drive train, simulated, whose step throws once, when a count
// shared by all its copies reaches zero: a grid cost that fails in one worker
// while the others could go on.
class CountdownPlant : public DriveTrainPlant {
 public:
  CountdownPlant(const DriveTrainParameters& parameters, const LagOptions& lag,
                 std::shared_ptr<std::atomic<long>> steps_left)
      : DriveTrainPlant(parameters, lag), steps_left_(std::move(steps_left)) {}

  std::unique_ptr<PlantModel> clone() const override {
    return std::make_unique<CountdownPlant>(*this);
  }
  AppliedTorques advance(double requested_capacity) override {
    if (--*steps_left_ == 0) throw std::runtime_error("step count reached");
    return DriveTrainPlant::advance(requested_capacity);
  }

 private:
  std::shared_ptr<std::atomic<long>> steps_left_;
};

class CountdownFactory : public PlantFactory {
 public:
  CountdownFactory(const DriveTrainParameters& parameters,
                   std::shared_ptr<std::atomic<long>> steps_left)
      : parameters_(parameters), steps_left_(std::move(steps_left)) {}

  std::unique_ptr<PlantModel> make(const LagOptions& lag,
                                   const PlantDisturbance& disturbance) const override {
    return std::make_unique<CountdownPlant>(disturbedPlant(parameters_, disturbance), lag,
                                            steps_left_);
  }
  bool isRigidModel() const override { return false; }

 private:
  DriveTrainParameters parameters_;
  std::shared_ptr<std::atomic<long>> steps_left_;
};

TEST(PiGainFit, AWorkersErrorReachesTheCallerAndStopsTheGrid) {
  const std::string dir = testing::configDir();
  ExperimentConfig config = loadExperimentConfig(dir + "/experiments/smooth.yaml");
  config.training_references = 2;
  PlantConfig plant = loadPlantConfig(dir + "/plant.yaml");
  const auto steps_left = std::make_shared<std::atomic<long>>(0);
  plant.model = std::make_shared<CountdownFactory>(plant.drive_train, steps_left);
  const Experiment experiment(plant, config);
  PiFitConfig grid;
  grid.proportional_points = 10;
  grid.integral_points = 10;
  const PiGainFit fit(experiment, grid);

  *steps_left = 1L << 40;
  fit.cost({1.0, 1.0});
  const long point_steps = (1L << 40) - *steps_left;
  ASSERT_GT(point_steps, 0);
  for (const int threads : {1, 2, 7}) {
    // The count is reached in the grid's fourth point.
    *steps_left = 3 * point_steps + point_steps / 2;
    try {
      fit.fit(threads);
      ADD_FAILURE() << threads << " thread(s): the fit did not throw";
    } catch (const std::runtime_error& error) {
      EXPECT_STREQ(error.what(), "step count reached") << threads << " thread(s)";
    }
    // The other workers finish the point they hold and take no further one.
    EXPECT_LE(-*steps_left, (threads - 1) * point_steps) << threads << " thread(s)";
  }
}

}  // namespace
}  // namespace ppo_tracking
