#pragma once

#include <string>

#include "ppo_tracking/control/controller.hpp"

namespace ppo_tracking {

// Which reference value the error compares w_in,k with: the causal r_k (the
// package's PI since the start) or the next value r_k+1, the form the
// paper's gains fit (PROTOCOL.md "PI controller"; "PI+1" in the tables).
enum class PiErrorReference { Current = 0, Next = 1 };

// The form of the law the gains belong to; gains files record it.
struct PiForm {
  PiErrorReference error_reference = PiErrorReference::Current;
  // Conditional integration (anti-windup): the error is not integrated in a
  // step where T_cap is clamped at 0 and integrating would push it lower.
  bool conditional_integration = false;

  // How many future reference values the law reads (0 or 1).
  int horizon() const { return error_reference == PiErrorReference::Next ? 1 : 0; }
  // "PI", "PI+1", "PI (CI)", "PI+1 (CI)"
  std::string name() const;
};

struct PiGains {
  PiGains() = default;
  PiGains(double proportional_gain, double integral_gain, PiForm law_form = {})
      : proportional(proportional_gain), integral(integral_gain), form(law_form) {}

  double proportional = 0.0;  // K_P, Nm s/rad
  double integral = 0.0;      // K_I, Nm/rad
  PiForm form;
};

// T_cap = max(0, T_in + K_P e_k + K_I dT sum_{j<=k} e_j), e_k = w_in,k - w_ref
// with w_ref = r_k or r_k+1 (PiForm). The T_in feed-forward is a bumpless
// start (PROTOCOL.md). Templated so the gain fit can differentiate episodes
// with Ceres' Jets.
template <typename T>
class PiLaw {
 public:
  PiLaw(T proportional, T integral, double input_torque, double time_step, PiForm form = {})
      : kp_(proportional),
        ki_(integral),
        input_torque_(input_torque),
        time_step_(time_step),
        conditional_(form.conditional_integration) {}

  void reset() { error_sum_ = T(0); }

  // `reference` is the value the form compares with (r_k or r_k+1).
  T capacityTorque(T input_speed, double reference) {
    const T error = input_speed - T(reference);
    const T integrated = error_sum_ + error;
    const T u = T(input_torque_) + kp_ * error + ki_ * T(time_step_) * integrated;
    if (conditional_ && u < T(0) && ki_ * error < T(0)) {
      const T held = T(input_torque_) + kp_ * error + ki_ * T(time_step_) * error_sum_;
      return held > T(0) ? held : T(0);
    }
    error_sum_ = integrated;
    return u > T(0) ? u : T(0);
  }

 private:
  T kp_;
  T ki_;
  double input_torque_;
  double time_step_;
  bool conditional_;
  T error_sum_ = T(0);
};

class PiController : public Controller {
 public:
  PiController(PiGains gains, double input_torque, double time_step);

  std::string name() const override { return gains_.form.name(); }
  int horizon() const override { return gains_.form.horizon(); }
  void reset() override { law_.reset(); }
  double capacityTorque(const DriveTrainState<double>& state, const Horizon& horizon) override {
    return law_.capacityTorque(state.input_speed, horizon[gains_.form.horizon()]);
  }

  const PiGains& gains() const { return gains_; }

 private:
  PiGains gains_;
  PiLaw<double> law_;
};

// Largest |K_P|, |K_I| a gains file or SetPiGains may hold.
constexpr double kMaxPiGain = 1e6;

// The gains file the fit writes and the PI node and evaluation load; a file
// without the form's keys (written before them) holds the causal form. The
// file names the experiment it was fitted for; loading it for another one
// (or a file naming none) throws ConfigError.
void writePiGains(const std::string& path, const std::string& experiment, const PiGains& gains,
                  double cost);
PiGains loadPiGains(const std::string& path, const std::string& experiment);

}  // namespace ppo_tracking
