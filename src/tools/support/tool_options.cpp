#include "tool_options.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <thread>

#include "command_line.hpp"
#include "ppo_tracking/control/argument.hpp"

namespace ppo_tracking {

namespace {

void declareConfigDir(CLI::App& app, std::string& config_dir, const std::string& contents) {
  app.add_option("--config-dir", config_dir,
                 "folder with " + contents + " (default: the package's config)");
}

// One `part` (row, column) per PI gains file, oracle horizon, policy and
// registered controller.
void declareControllerRows(CLI::App& app, ControllerRowOptions& o, const std::string& part) {
  app.add_option("--pi-gains", o.pi_gains,
                 "comma-separated PI gains YAMLs from fit_pi_gains, one PI " + part +
                     " each, labelled by its form (PI, PI+1; none when empty)");
  app.add_option("--oracle-horizons", o.oracle_horizons,
                 "comma-separated preview horizons N of the oracle " + part +
                     "s, each <= " + std::to_string(kMaxOracleHorizon) + " (empty: none)")
      ->capture_default_str();
  app.add_option("--policies", o.policies,
                 "comma-separated LABEL=WEIGHTS or WEIGHTS (label: its argument); one label "
                 "pools runs");
  app.add_option("--controller", o.controllers,
                 "a registered controller, NAME or NAME:KEY=VALUE,KEY=VALUE (repeatable), e.g. "
                 "oracle:horizon=3, pi:gains=FILE, policy:weights=FILE")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_flag("--list-controllers", o.list_controllers,
               "print the registered controllers (with PPO_TRACKING_PLUGINS' ones) and exit");
}

}  // namespace

int defaultJobs() {
  return std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, kMaxJobs);
}

void declareOptions(CLI::App& app, FitPiGainsOptions& o) {
  app.description(
      "Grid search over (K_P, K_I), then Ceres LBFGS, minimising the mean cost over the "
      "experiment's training references.");
  app.add_option("--experiment", o.experiment, "experiment name or YAML path")
      ->capture_default_str();
  declareConfigDir(app, o.config_dir, "plant.yaml, pi_fit.yaml, experiments/");
  app.add_option("--output", o.output,
                 "gains YAML to write (default: results/pi_gains/<experiment>.yaml)");
  app.add_option("--error-reference", o.error_reference,
                 "the error's reference value: 'current' (e_k = w_in,k - r_k) or 'next' "
                 "(e_k = w_in,k - r_k+1, the paper's PI, \"PI+1\")")
      ->capture_default_str()
      ->check(CLI::IsMember({"current", "next"}));
  app.add_flag("--conditional-integration", o.conditional_integration,
               "anti-windup: no integration while T_cap is clamped at 0 and the error pushes it "
               "lower");
  app.add_flag("--nonnegative-integral", o.nonnegative_integral, "constrain K_I >= 0");
  app.add_flag("--quiet", o.quiet, "print the result only, not Ceres' full report");
  app.add_option("--jobs", o.jobs,
                 "threads costing the grid's points (the gains do not depend on it), at most " +
                     std::to_string(kMaxJobs))
      ->capture_default_str()
      ->check(CLI::Range(1, kMaxJobs));
}

void declareOptions(CLI::App& app, EvaluateOptions& o) {
  app.description("Scores PI, the preview oracle and saved PPO policies on the test references.");
  app.add_option("--experiment", o.experiment, "experiment name or YAML path (its test references)")
      ->capture_default_str();
  declareConfigDir(app, o.config_dir, "plant.yaml and experiments/");
  declareControllerRows(app, o, "row");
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
  declareControllerRows(app, o, "column");
  app.add_option("--output", o.output, "CSV to write (default: results/<experiment>/trace.csv)");
}

void declareOptions(CLI::App& app, ExportPolicyOptions& o) {
  app.description(
      "Writes a policy's mean action T_cap = max(0, u) as C99 and/or ONNX, and/or its weights as "
      "a numpy .npz archive.");
  app.add_option("--weights", o.weights, "weights file of the policy (from train)")->required();
  app.add_option("--c", o.c, "folder for <name>.h and <name>.c (no C when empty)");
  app.add_option("--onnx", o.onnx, "ONNX model file to write (no ONNX when empty)");
  app.add_option("--npz", o.npz,
                 "numpy .npz file to write: actor and critic weights (torch.nn.Linear layout), "
                 "log_std, argument, horizon, centring, activations (none when empty)");
  app.add_option("--name", o.name, "prefix of the C symbols, lower-case (macros: upper-case)")
      ->capture_default_str();
  app.add_option("--tanh", o.tanh,
                 "tanh in the C: rational (the engine's approximation, no library) or libm")
      ->check(CLI::IsMember({"rational", "libm"}))
      ->capture_default_str();
}

namespace {

// The options that name runs and where they train, shared by train and
// best_actor_study.
void declareRunSelection(CLI::App& app, TrainOptions& o) {
  app.add_option("--experiment", o.experiment, "experiment name or YAML path")
      ->capture_default_str();
  app.add_option("--arguments", o.arguments,
                 "comma-separated argument layouts: CPPO, GPPO<N>, RPPO<N>, SPPO<N>")
      ->capture_default_str();
  app.add_option("--runs", o.runs, "runs per row (default: training.runs of the PPO config)")
      ->check(CLI::Range(1, kMaxRunIndex + 1));
  app.add_option("--first-run", o.first_run,
                 "index of the first run, in 0.." + std::to_string(kMaxRunIndex))
      ->capture_default_str()
      ->check(CLI::Range(0, kMaxRunIndex));
  app.add_option("--episodes", o.episodes, "episodes per run (default: training.episodes)")
      ->check(CLI::Range(1, kMaxEpisodes));
  app.add_option("--shard", o.shard, "i/n: train jobs i, i+n, i+2n, ... of the list")
      ->capture_default_str();
  declareConfigDir(app, o.config_dir, "plant.yaml, ppo.yaml, experiments/");
  app.add_option("--ppo-config", o.ppo_config, "PPO config YAML (default: <config-dir>/ppo.yaml)");
  app.add_option("--results", o.results, "results folder")->capture_default_str();
}

}  // namespace

void declareOptions(CLI::App& app, TrainOptions& o) {
  app.description(
      "Trains PPO runs of the paper's protocol. Finished runs are skipped, interrupted runs "
      "resume from their checkpoint.");
  declareRunSelection(app, o);
  app.add_option(
      "--plan", o.plan,
      "'paper': every row of the paper's three tables; 'beyond': the rows beyond the "
      "paper (SPPO, robust training); 'compliant': the rows on the compliant plant (PROTOCOL.md); "
      "each replaces --experiment and --arguments");
  app.add_option("--evaluation-references", o.evaluation_references,
                 "evaluation references the best actor is chosen by (default: "
                 "training.evaluation_references, 1 as in the paper)")
      ->check(CLI::Range(1, kMaxEvaluationReferences));
  app.add_option("--jobs", o.jobs,
                 "runs trained in parallel (one thread each), at most " + std::to_string(kMaxJobs))
      ->capture_default_str()
      ->check(CLI::Range(1, kMaxJobs));
}

void declareOptions(CLI::App& app, BestActorStudyOptions& o) {
  app.description(
      "Trains runs of the paper's protocol and chooses each run's best actor by 1, 5, 10, ... "
      "evaluation references at once; writes best_actor_study.json per run. Finished runs are "
      "skipped; an interrupted run starts again.");
  o.runs.results = "results/best_actor";
  declareRunSelection(app, o.runs);
  app.add_option("--counts", o.counts,
                 "comma-separated numbers K of evaluation references, each in 1.." +
                     std::to_string(kMaxEvaluationReferences))
      ->capture_default_str();
}

std::vector<int> parseStudyCounts(const std::string& text) {
  std::vector<int> counts;
  for (const std::string& item : splitList(text, "--counts")) {
    const int count = parseInteger(item, "--counts");
    if (count < 1 || count > kMaxEvaluationReferences)
      throw CommandLineError("--counts: " + item + " (expected 1 to " +
                             std::to_string(kMaxEvaluationReferences) + ")");
    counts.push_back(count);
  }
  return counts;
}

std::vector<TrainingJob> shardOf(const std::vector<TrainingJob>& jobs, const std::string& shard) {
  const auto slash = shard.find('/');
  if (slash == std::string::npos) throw CommandLineError("--shard: expected i/n, got " + shard);
  return selectShard(jobs, parseInteger(shard.substr(0, slash), "--shard"),
                     parseInteger(shard.substr(slash + 1), "--shard"));
}

std::vector<TrainingJob> trainingJobs(const TrainOptions& o, int runs) {
  if (!o.plan.empty()) {
    try {
      return plan(o.plan, runs);
    } catch (const std::invalid_argument& e) {
      throw CommandLineError(std::string("--plan: ") + e.what());
    }
  }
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
