#pragma once

#include <cstdint>
#include <string>

#include "ppo_tracking/control/controller.hpp"

namespace ppo_tracking {

// The signature of <name>_capacity_torque in the C that export_policy writes.
using GeneratedPolicyFunction = float (*)(double input_speed, double output_speed,
                                          const double* reference, int* status);

// A policy exported to C, compiled into the program, as a Controller: the
// deployed code in the episode runner and the ROS graph. `argument` and
// `horizon` are the export's <NAME>_ARGUMENT and <NAME>_HORIZON. A call the
// function refuses (non-finite input or output) gives T_cap = 0, as the
// function returns, and is counted.
class GeneratedPolicyController : public Controller {
 public:
  GeneratedPolicyController(std::string argument, int horizon, GeneratedPolicyFunction function)
      : argument_(std::move(argument)), horizon_(horizon), function_(function) {}

  std::string name() const override { return argument_; }
  int horizon() const override { return horizon_; }
  void reset() override {}
  double capacityTorque(const DriveTrainState<double>& state, const Horizon& horizon) override {
    int status = 0;
    const float t_cap = function_(state.input_speed, state.output_speed, horizon.values, &status);
    refused_ += status != 0;
    return t_cap;
  }

  std::uint64_t refusedCalls() const { return refused_; }

 private:
  std::string argument_;
  int horizon_;
  GeneratedPolicyFunction function_;
  std::uint64_t refused_ = 0;
};

}  // namespace ppo_tracking
