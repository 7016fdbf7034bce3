#pragma once

#include <cmath>
#include <limits>

namespace ppo_tracking {

// The paper's Table "Parameters of the simple drive train model" plus the
// initial slip of PROTOCOL.md.
struct DriveTrainParameters {
  double input_inertia = 0.209;       // J_in, kg m^2
  double output_inertia = 86.6033;    // J_out, kg m^2
  double transmission_ratio = 10.02;  // theta
  double input_torque = 20.0;         // T_in, Nm
  double output_damping = 2.0;        // eta, Nms/rad
  double time_step = 0.01;            // dT, s
  double initial_slip = 108.8;        // w_in - theta w_out at k = 0, rad/s
  // Largest capacity torque the clutch can apply (robustness studies; the
  // paper's plant has none).
  double capacity_limit = std::numeric_limits<double>::infinity();
};

// First-order lag (PT1) on the clutch torque, used in the discontinuity
// experiment.
struct LagOptions {
  bool enabled = false;
  double cutoff_frequency = 100.0;  // f_g, Hz
};

template <typename T>
struct DriveTrainState {
  T input_speed;    // w_in, rad/s
  T output_speed;   // w_out, rad/s
  T lagged_torque;  // T'_cl,k-1 of the PT1 (T_in before the first step)
};

// The exact discretisation x_k+1 = A x_k + B1 T_cl,k + B2 T_in of
//   J_in  dw_in/dt  = -T_cl + T_in
//   J_out dw_out/dt = theta T_cl - eta w_out
// with T_cl = T_cap sign(w_in - theta w_out). Templated on the scalar so
// Ceres' Jets pass through for the PI gain fit.
template <typename T>
class DriveTrain {
 public:
  using State = DriveTrainState<T>;

  DriveTrain(const DriveTrainParameters& p, const LagOptions& lag)
      : p_(p),
        lag_enabled_(lag.enabled),
        lag_a_(std::exp(-2.0 * M_PI * lag.cutoff_frequency * p.time_step)),
        decay_(std::exp(-p.output_damping * p.time_step / p.output_inertia)),
        b1_in_(-p.time_step / p.input_inertia),
        b1_out_(p.transmission_ratio / p.output_damping * (1.0 - decay_)),
        b2_in_(p.time_step / p.input_inertia) {}

  const DriveTrainParameters& parameters() const { return p_; }
  double lagCoefficient() const { return lag_enabled_ ? lag_a_ : 0.0; }

  // w_out,0 is chosen so that the initial slip is the configured one for any
  // starting input speed (PROTOCOL.md "Initial state").
  State initialState(T input_speed) const {
    return {input_speed, (input_speed - p_.initial_slip) / p_.transmission_ratio,
            T(p_.input_torque)};
  }

  T slip(const State& x) const { return x.input_speed - p_.transmission_ratio * x.output_speed; }

  // T_cl = T_cap sign(slip) for a requested capacity; the capacity is
  // clamped to 0 <= T_cap (an exploring actor may request less) and to the
  // capacity limit.
  T clutchTorque(const State& x, T requested_capacity) const {
    T capacity = requested_capacity > T(0) ? requested_capacity : T(0);
    if (capacity > T(p_.capacity_limit)) capacity = T(p_.capacity_limit);
    const T s = slip(x);
    if (s > T(0)) return capacity;
    if (s < T(0)) return -capacity;
    return T(0);
  }

  // Advances one step with the clutch torque T_cl (from clutchTorque()).
  State step(const State& x, T clutch_torque) const {
    const T applied = lag_enabled_ ? T(lag_a_) * x.lagged_torque + T(1.0 - lag_a_) * clutch_torque
                                   : clutch_torque;
    return {x.input_speed + T(b1_in_) * applied + T(b2_in_ * p_.input_torque),
            T(decay_) * x.output_speed + T(b1_out_) * applied, applied};
  }

 private:
  DriveTrainParameters p_;
  bool lag_enabled_;
  double lag_a_;
  double decay_;
  double b1_in_;
  double b1_out_;
  double b2_in_;
};

}  // namespace ppo_tracking
