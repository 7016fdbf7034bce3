#include "ppo_tracking/plant/tracking_environment.hpp"

#include <stdexcept>

#include "ppo_tracking/plant/reward.hpp"

namespace ppo_tracking {

TrackingEnvironment::TrackingEnvironment(const DriveTrainParameters& plant, const LagOptions& lag,
                                         double beta)
    : drive_train_(plant, lag),
      beta_(beta),
      reference_({plant.initial_slip, plant.initial_slip}, plant.initial_slip),
      state_(drive_train_.initialState(plant.initial_slip)),
      observation_(state_) {}

void TrackingEnvironment::setMeasurementNoise(double noise, std::uint64_t seed) {
  noise_ = noise;
  noise_seed_ = seed;
  episodes_ = 0;
}

void TrackingEnvironment::reset(const Reference& reference) {
  reference_ = reference;
  state_ = drive_train_.initialState(reference.initialInputSpeed());
  k_ = 0;
  noise_random_ = Random(noise_seed_, episodes_++);
  observe();
}

void TrackingEnvironment::observe() {
  observation_ = state_;
  if (noise_ == 0.0) return;
  observation_.input_speed += noise_ * noise_random_.normal();
  observation_.output_speed += noise_ * noise_random_.normal();
}

Horizon TrackingEnvironment::horizon(int n) {
  horizon_.resize(n + 1);
  reference_.horizon(k_, n, horizon_.data());
  return {horizon_.data(), n + 1};
}

StepOutcome TrackingEnvironment::advance(double requested_capacity) {
  if (finished()) throw std::logic_error("episode finished: reset before advancing");
  const double clutch_torque = drive_train_.clutchTorque(state_, requested_capacity);
  state_ = drive_train_.step(state_, clutch_torque);
  ++k_;
  observe();
  const double reward = trackingReward(state_.input_speed, reference_.at(k_), clutch_torque, beta_,
                                       drive_train_.parameters().input_torque);
  return {reward, clutch_torque};
}

}  // namespace ppo_tracking
