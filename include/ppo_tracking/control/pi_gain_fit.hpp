#pragma once

#include <string>
#include <vector>

#include "ppo_tracking/control/pi_controller.hpp"
#include "ppo_tracking/experiment.hpp"

namespace ppo_tracking {

struct PiFitConfig {
  double proportional_min = 0.0;
  double proportional_max = 40.0;
  int proportional_points = 41;
  double integral_min = 0.0;
  double integral_max = 40.0;
  int integral_points = 41;
  int max_iterations = 200;
  // Constrain K_I >= 0 (optional key; the paper's gains are all positive).
  bool nonnegative_integral = false;
};

PiFitConfig loadPiFitConfig(const std::string& path);

struct PiFitResult {
  PiGains grid_gains;
  double grid_cost = 0.0;
  PiGains gains;
  double cost = 0.0;
  std::vector<double> gradient;  // d cost / d (K_P, K_I) at `gains`
  // |gradient|, projected on the feasible set: K_I = 0 on the bound counts
  // only d cost / d K_P (there d cost / d K_I >= 0 says the bound is optimal).
  double gradient_norm = 0.0;
  bool on_bound = false;  // K_I >= 0 was active
  std::string ceres_report;
  double grid_seconds = 0.0;
  double refine_seconds = 0.0;
};

// Fits (K_P, K_I) of a PI of the given form by minimising the mean cost
// (negative episodic reward) over the experiment's training references, the
// ones PPO trains on: a grid search to avoid local minima, then Ceres' LBFGS
// with automatic derivatives through the simulated episodes. With
// nonnegative_integral, an optimum at K_I < 0 is replaced by the best K_P at
// K_I = 0 (the constrained optimum when the cost is convex there). The grid's
// points are costed on `threads` threads; the result is the same for any
// thread count, bit for bit.
class PiGainFit {
 public:
  PiGainFit(const Experiment& experiment, PiFitConfig config, PiForm form = {});

  double cost(const PiGains& gains) const;
  // d cost / d (K_P, K_I)
  std::vector<double> gradient(const PiGains& gains) const;

  PiFitResult fit(int threads = 1) const;

 private:
  const Experiment& experiment_;
  PiFitConfig config_;
  PiForm form_;
  std::vector<Reference> references_;
};

}  // namespace ppo_tracking
