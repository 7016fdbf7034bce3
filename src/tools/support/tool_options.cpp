#include "tool_options.hpp"

#include <set>

#include "command_line.hpp"
#include "ppo_tracking/control/argument.hpp"

namespace ppo_tracking {

namespace {

void declareConfigDir(CLI::App& app, std::string& config_dir, const std::string& contents) {
  app.add_option("--config-dir", config_dir,
                 "folder with " + contents + " (default: the package's config)");
}

}  // namespace

void declareOptions(CLI::App& app, FitPiGainsOptions& o) {
  app.description(
      "Grid search over (K_P, K_I), then Ceres LBFGS, minimising the mean cost over the "
      "experiment's training references.");
  app.add_option("--experiment", o.experiment, "experiment name or YAML path")
      ->capture_default_str();
  declareConfigDir(app, o.config_dir, "plant.yaml, pi_fit.yaml, experiments/");
  app.add_option("--output", o.output,
                 "gains YAML to write (default: results/pi_gains/<experiment>.yaml)");
  app.add_flag("--quiet", o.quiet, "print the result only, not Ceres' full report");
}

void declareOptions(CLI::App& app, EvaluateOptions& o) {
  app.description("Scores PI, the preview oracle and saved PPO policies on the test references.");
  app.add_option("--experiment", o.experiment, "experiment name or YAML path (its test references)")
      ->capture_default_str();
  declareConfigDir(app, o.config_dir, "plant.yaml and experiments/");
  app.add_option("--pi-gains", o.pi_gains,
                 "PI gains YAML from fit_pi_gains (no PI row when empty)");
  app.add_option("--oracle-horizons", o.oracle_horizons,
                 "comma-separated preview horizons N of the oracle rows, each <= " +
                     std::to_string(kMaxOracleHorizon) + " (empty: none)")
      ->capture_default_str();
  app.add_option(
      "--policies", o.policies,
      "comma-separated LABEL=WEIGHTS or WEIGHTS (label: its argument); one label pools runs");
  app.add_option("--robustness", o.robustness,
                 "robustness study YAML: score every row on each scenario");
  app.add_option("--output", o.output,
                 "JSON file for the table (default: results/<experiment>/evaluation.json)");
}

void declareOptions(CLI::App& app, TraceOptions& o) {
  app.description("Plays one test reference with each controller and writes a CSV.");
  app.add_option("--experiment", o.experiment, "experiment name or YAML path")
      ->capture_default_str();
  declareConfigDir(app, o.config_dir, "plant.yaml and experiments/");
  app.add_option("--reference", o.reference, "index of the test reference")->capture_default_str();
  app.add_option("--pi-gains", o.pi_gains, "PI gains YAML (no PI column when empty)");
  app.add_option("--oracle-horizons", o.oracle_horizons,
                 "comma-separated oracle horizons, each <= " + std::to_string(kMaxOracleHorizon));
  app.add_option("--policies", o.policies, "comma-separated LABEL=WEIGHTS or WEIGHTS");
  app.add_option("--output", o.output, "CSV to write (default: results/<experiment>/trace.csv)");
}

void declareOptions(CLI::App& app, TrainOptions& o) {
  app.description(
      "Trains PPO runs of the paper's protocol. Finished runs are skipped, interrupted runs "
      "resume from their checkpoint.");
  app.add_option("--experiment", o.experiment,
                 "experiment name or YAML path (ignored with --plan paper)")
      ->capture_default_str();
  app.add_option("--arguments", o.arguments,
                 "comma-separated argument layouts: CPPO, GPPO<N>, RPPO<N>")
      ->capture_default_str();
  app.add_option("--plan", o.plan, "'paper': every row of the paper's three tables");
  app.add_option("--runs", o.runs, "runs per row (default: training.runs of the PPO config)")
      ->check(CLI::PositiveNumber);
  app.add_option("--first-run", o.first_run,
                 "index of the first run, in 0.." + std::to_string(kMaxRunIndex))
      ->capture_default_str()
      ->check(CLI::Range(0, kMaxRunIndex));
  app.add_option("--episodes", o.episodes, "episodes per run (default: training.episodes)")
      ->check(CLI::PositiveNumber);
  app.add_option("--shard", o.shard, "i/n: train jobs i, i+n, i+2n, ... of the list")
      ->capture_default_str();
  app.add_option("--jobs", o.jobs, "runs trained in parallel (one thread each)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  declareConfigDir(app, o.config_dir, "plant.yaml, ppo.yaml, experiments/");
  app.add_option("--ppo-config", o.ppo_config, "PPO config YAML (default: <config-dir>/ppo.yaml)");
  app.add_option("--results", o.results, "results folder")->capture_default_str();
}

std::vector<TrainingJob> trainingJobs(const TrainOptions& o, int runs) {
  if (o.plan == "paper") return paperPlan(runs);
  if (!o.plan.empty()) throw CommandLineError("--plan: unknown plan '" + o.plan + "' (paper)");
  if (runs < 1) throw CommandLineError("--runs: expected at least 1 run");
  if (o.first_run < 0 || runs - 1 > kMaxRunIndex - o.first_run)
    throw CommandLineError("--first-run " + std::to_string(o.first_run) + " with " +
                           std::to_string(runs) + " runs: run indices must stay in 0.." +
                           std::to_string(kMaxRunIndex));
  std::vector<std::string> arguments;
  std::set<std::string> seen;
  for (const std::string& argument : splitList(o.arguments, "--arguments")) {
    const std::string name = ArgumentLayout::parse(argument).name();
    if (!seen.insert(name).second)
      throw CommandLineError("--arguments: " + name + " given twice ('" + o.arguments +
                             "'): both would train the same run folders");
    arguments.push_back(argument);
  }
  std::vector<TrainingJob> jobs;
  for (int run = 0; run < runs; ++run)
    for (const std::string& argument : arguments)
      jobs.push_back({o.experiment, argument, o.first_run + run});
  return jobs;
}

}  // namespace ppo_tracking
