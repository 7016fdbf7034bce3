#include "ppo_tracking/control/pi_gain_fit.hpp"

// GCC 12 with AVX-512 flags Eigen's packet loads of Ceres' Jet<double, 2> as
// out of bounds; the loads are masked (a false positive, seen only here).
#pragma GCC diagnostic ignored "-Warray-bounds"

#include <ceres/ceres.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <future>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "ppo_tracking/io/config_section.hpp"
#include "ppo_tracking/plant/reward.hpp"

namespace ppo_tracking {

PiFitConfig loadPiFitConfig(const std::string& path) {
  ConfigSection fit = ConfigSection::fromFile(path, "pi_fit");
  PiFitConfig c;
  c.proportional_min = fit.number("proportional_min", Range::nonNegative());
  c.proportional_max = fit.number("proportional_max", Range::between(c.proportional_min, 1e6));
  c.proportional_points = static_cast<int>(fit.integer("proportional_points", 2, 10000));
  c.integral_min = fit.number("integral_min", Range::nonNegative());
  c.integral_max = fit.number("integral_max", Range::between(c.integral_min, 1e6));
  c.integral_points = static_cast<int>(fit.integer("integral_points", 2, 10000));
  c.max_iterations = static_cast<int>(fit.integer("max_iterations", 1, 100000));
  if (fit.has("nonnegative_integral")) c.nonnegative_integral = fit.boolean("nonnegative_integral");
  fit.finish();
  return c;
}

namespace {

// Mean over references of the negative episodic reward of PI(K_P, K_I) on
// the paper's rigid drive train, templated for Ceres' Jets: exact gradients
// where the plant is that model.
class PiEpisodesCost {
 public:
  PiEpisodesCost(const Experiment& experiment, const std::vector<Reference>& references,
                 PiForm form)
      : experiment_(experiment), references_(references), form_(form) {}

  template <typename T>
  bool operator()(const T* gains, T* cost) const {
    const DriveTrainParameters& p = experiment_.plant().drive_train;
    const DriveTrain<T> plant(p, experiment_.config().lag);
    const double beta = experiment_.config().reward_beta;
    PiLaw<T> pi(gains[0], gains[1], p.input_torque, p.time_step, form_);
    const int ahead = form_.horizon();
    T sum(0);
    for (const Reference& reference : references_) {
      auto state = plant.initialState(T(reference.initialInputSpeed()));
      pi.reset();
      for (int k = 0; k < reference.steps(); ++k) {
        const T clutch = plant.clutchTorque(
            state, pi.capacityTorque(state.input_speed, reference.at(k + ahead)));
        state = plant.step(state, clutch);
        sum -= trackingReward(state.input_speed, reference.at(k + 1), clutch, beta, p.input_torque);
      }
    }
    *cost = sum / T(static_cast<double>(references_.size()));
    return true;
  }

 private:
  const Experiment& experiment_;
  const std::vector<Reference>& references_;
  PiForm form_;
};

// The same mean cost simulated on the experiment's plant, whatever its class
// (gradients by central differences).
class SimulatedPiCost {
 public:
  SimulatedPiCost(const Experiment& experiment, const std::vector<Reference>& references,
                  PiForm form)
      : experiment_(experiment), references_(references), form_(form) {}

  bool operator()(const double* gains, double* cost) const {
    const DriveTrainParameters& p = experiment_.plant().drive_train;
    PiController pi({gains[0], gains[1], form_}, p.input_torque, p.time_step);
    TrackingEnvironment environment = experiment_.makeEnvironment();
    double sum = 0.0;
    for (const Reference& reference : references_) {
      environment.reset(reference);
      pi.reset();
      while (!environment.finished())
        sum -= environment
                   .advance(pi.capacityTorque(environment.observation(),
                                              environment.horizon(pi.horizon())))
                   .reward;
    }
    *cost = sum / static_cast<double>(references_.size());
    return std::isfinite(*cost);
  }

 private:
  const Experiment& experiment_;
  const std::vector<Reference>& references_;
  PiForm form_;
};

// A cost as a function of K_P alone, at K_I = 0.
template <typename Cost>
class ProportionalOnlyCost {
 public:
  explicit ProportionalOnlyCost(Cost cost) : cost_(std::move(cost)) {}

  template <typename T>
  bool operator()(const T* proportional, T* cost) const {
    const T gains[2] = {proportional[0], T(0)};
    return cost_(gains, cost);
  }

 private:
  Cost cost_;
};

// The cost of `wrap(PiEpisodesCost)` with its exact gradient where the plant
// is the rigid model, else of `wrap(SimulatedPiCost)` by central differences.
template <int Parameters, typename Wrap>
ceres::FirstOrderFunction* costFunction(const Experiment& experiment,
                                        const std::vector<Reference>& references, PiForm form,
                                        Wrap&& wrap) {
  if (experiment.plant().model->isRigidModel()) {
    auto* cost = wrap(PiEpisodesCost(experiment, references, form));
    return new ceres::AutoDiffFirstOrderFunction<std::remove_pointer_t<decltype(cost)>, Parameters>(
        cost);
  }
  auto* cost = wrap(SimulatedPiCost(experiment, references, form));
  return new ceres::NumericDiffFirstOrderFunction<std::remove_pointer_t<decltype(cost)>,
                                                  ceres::CENTRAL, Parameters>(cost);
}

ceres::FirstOrderFunction* gainsCost(const Experiment& experiment,
                                     const std::vector<Reference>& references, PiForm form) {
  return costFunction<2>(experiment, references, form,
                         [](auto cost) { return new decltype(cost)(std::move(cost)); });
}

ceres::FirstOrderFunction* proportionalCost(const Experiment& experiment,
                                            const std::vector<Reference>& references, PiForm form) {
  return costFunction<1>(experiment, references, form, [](auto cost) {
    return new ProportionalOnlyCost<decltype(cost)>(std::move(cost));
  });
}

// Ceres' LBFGS on `cost` from `parameters` (updated in place).
ceres::GradientProblemSolver::Summary minimise(ceres::FirstOrderFunction* cost, double* parameters,
                                               int max_iterations) {
  ceres::GradientProblem problem(cost);
  ceres::GradientProblemSolver::Options options;
  options.line_search_direction_type = ceres::LBFGS;
  options.max_num_iterations = max_iterations;
  options.function_tolerance = 1e-12;
  options.gradient_tolerance = 1e-10;
  options.parameter_tolerance = 1e-12;
  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(options, problem, parameters, &summary);
  return summary;
}

// value(0), ..., value(count - 1) on `threads` threads. Each index is
// evaluated once, by whichever thread takes it, so the values do not depend
// on the thread count. The first exception stops the remaining indices.
template <typename Value>
std::vector<double> evaluateAll(int count, int threads, const Value& value) {
  std::vector<double> values(count);
  std::atomic<int> next{0};
  const auto work = [&] {
    for (int k; (k = next++) < count;) {
      try {
        values[k] = value(k);
      } catch (...) {
        next = count;
        throw;
      }
    }
  };
  // A throwing worker's get() rethrows; the other futures wait for their
  // workers as they are destroyed.
  std::vector<std::future<void>> workers;
  for (int t = 0; t < threads; ++t) workers.push_back(std::async(std::launch::async, work));
  for (auto& worker : workers) worker.get();
  return values;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

PiGainFit::PiGainFit(const Experiment& experiment, PiFitConfig config, PiForm form)
    : experiment_(experiment),
      config_(config),
      form_(form),
      references_(experiment.trainingReferences()) {}

double PiGainFit::cost(const PiGains& gains) const {
  const double parameters[2] = {gains.proportional, gains.integral};
  double value = 0.0;
  if (experiment_.plant().model->isRigidModel())
    PiEpisodesCost(experiment_, references_, form_)(parameters, &value);
  else
    SimulatedPiCost(experiment_, references_, form_)(parameters, &value);
  return value;
}

std::vector<double> PiGainFit::gradient(const PiGains& gains) const {
  const std::unique_ptr<ceres::FirstOrderFunction> function(
      gainsCost(experiment_, references_, form_));
  const double parameters[2] = {gains.proportional, gains.integral};
  double value = 0.0;
  std::vector<double> g(2);
  function->Evaluate(parameters, &value, g.data());
  return g;
}

PiFitResult PiGainFit::fit(int threads) const {
  if (threads < 1)
    throw std::invalid_argument("PiGainFit::fit: threads " + std::to_string(threads) +
                                " (expected at least 1)");
  PiFitResult result;
  const auto grid_start = std::chrono::steady_clock::now();
  const int columns = config_.integral_points;
  const auto point = [&](int k) {
    const int i = k / columns;
    const int j = k % columns;
    return PiGains{
        config_.proportional_min + (config_.proportional_max - config_.proportional_min) * i /
                                       (config_.proportional_points - 1),
        config_.integral_min + (config_.integral_max - config_.integral_min) * j / (columns - 1)};
  };
  const std::vector<double> costs = evaluateAll(config_.proportional_points * columns, threads,
                                                [&](int k) { return cost(point(k)); });
  // The first minimum in (K_P, K_I) order, whatever the thread count.
  result.grid_cost = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < costs.size(); ++k) {
    if (costs[k] < result.grid_cost) {
      result.grid_cost = costs[k];
      result.grid_gains = point(static_cast<int>(k));
    }
  }
  result.grid_seconds = secondsSince(grid_start);

  const auto refine_start = std::chrono::steady_clock::now();
  double parameters[2] = {result.grid_gains.proportional, result.grid_gains.integral};
  ceres::GradientProblemSolver::Summary summary =
      minimise(gainsCost(experiment_, references_, form_), parameters, config_.max_iterations);
  result.ceres_report = summary.FullReport();
  if (config_.nonnegative_integral && parameters[1] < 0.0) {
    result.on_bound = true;
    parameters[0] = result.grid_gains.proportional;
    parameters[1] = 0.0;
    summary = minimise(proportionalCost(experiment_, references_, form_), parameters,
                       config_.max_iterations);
    result.ceres_report +=
        "\nK_I < 0 at the optimum: K_P refined at K_I = 0\n" + summary.FullReport();
  }
  result.refine_seconds = secondsSince(refine_start);

  result.gains = {parameters[0], parameters[1], form_};
  result.cost = cost(result.gains);
  result.gradient = gradient(result.gains);
  result.gradient_norm = result.on_bound ? std::abs(result.gradient[0])
                                         : std::hypot(result.gradient[0], result.gradient[1]);
  return result;
}

}  // namespace ppo_tracking
