#pragma once

#include <cstdint>
#include <vector>

#include "ppo_tracking/plant/drive_train.hpp"
#include "ppo_tracking/random.hpp"
#include "ppo_tracking/reference/reference.hpp"

namespace ppo_tracking {

struct StepOutcome {
  double reward;
  double clutch_torque;  // T_cl,k as applied before the lag (the reward's T_cl)
};

// One episode of the tracking task: the drive train, the reference it must
// follow and the reward. Trainer, evaluation and the ROS plant all step it.
class TrackingEnvironment {
 public:
  TrackingEnvironment(const DriveTrainParameters& plant, const LagOptions& lag, double beta);

  void reset(const Reference& reference);

  // Gaussian noise of std `noise` on the speeds controllers observe; episode
  // i after this call draws from stream i of `seed`.
  void setMeasurementNoise(double noise, std::uint64_t seed);

  // The true state (reward, recording) and what a controller observes.
  const DriveTrainState<double>& state() const { return state_; }
  const DriveTrainState<double>& observation() const { return observation_; }
  const DriveTrain<double>& driveTrain() const { return drive_train_; }
  const Reference& reference() const { return reference_; }
  double beta() const { return beta_; }
  int step() const { return k_; }
  bool finished() const { return k_ >= reference_.steps(); }

  // r_k .. r_k+N of the current step; valid until the next call.
  Horizon horizon(int n);

  // Applies a requested capacity torque (clamped to >= 0) for one step.
  StepOutcome advance(double requested_capacity);

 private:
  DriveTrain<double> drive_train_;
  double beta_;
  Reference reference_;
  DriveTrainState<double> state_;
  DriveTrainState<double> observation_;
  int k_ = 0;
  double noise_ = 0.0;
  std::uint64_t noise_seed_ = 0;
  std::uint64_t episodes_ = 0;
  Random noise_random_{0};

  void observe();
  std::vector<double> horizon_;
};

}  // namespace ppo_tracking
