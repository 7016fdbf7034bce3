#pragma once

#include <string>

#include "ppo_tracking/control/controller.hpp"

namespace ppo_tracking {

struct PiGains {
  double proportional = 0.0;  // K_P, Nm s/rad
  double integral = 0.0;      // K_I, Nm/rad
};

// T_cap = max(0, T_in + K_P e_k + K_I dT sum_{j<=k} e_j), e = w_in - w_ref.
// The T_in feed-forward is a bumpless start (PROTOCOL.md). Templated so the
// gain fit can differentiate episodes with Ceres' Jets.
template <typename T>
class PiLaw {
 public:
  PiLaw(T proportional, T integral, double input_torque, double time_step)
      : kp_(proportional), ki_(integral), input_torque_(input_torque), time_step_(time_step) {}

  void reset() { error_sum_ = T(0); }

  T capacityTorque(T input_speed, double reference) {
    const T error = input_speed - T(reference);
    error_sum_ += error;
    const T u = T(input_torque_) + kp_ * error + ki_ * T(time_step_) * error_sum_;
    return u > T(0) ? u : T(0);
  }

 private:
  T kp_;
  T ki_;
  double input_torque_;
  double time_step_;
  T error_sum_ = T(0);
};

class PiController : public Controller {
 public:
  PiController(PiGains gains, double input_torque, double time_step);

  std::string name() const override { return "PI"; }
  int horizon() const override { return 0; }
  void reset() override { law_.reset(); }
  double capacityTorque(const DriveTrainState<double>& state, const Horizon& horizon) override {
    return law_.capacityTorque(state.input_speed, horizon[0]);
  }

  const PiGains& gains() const { return gains_; }

 private:
  PiGains gains_;
  PiLaw<double> law_;
};

// Largest |K_P|, |K_I| a gains file or SetPiGains may hold.
constexpr double kMaxPiGain = 1e6;

// The gains file the fit writes and the PI node and evaluation load. The
// file names the experiment it was fitted for; loading it for another one
// (or a file naming none) throws ConfigError.
void writePiGains(const std::string& path, const std::string& experiment, const PiGains& gains,
                  double cost);
PiGains loadPiGains(const std::string& path, const std::string& experiment);

}  // namespace ppo_tracking
