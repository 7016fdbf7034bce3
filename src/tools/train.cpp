// Trains PPO agents headless: one experiment and argument layouts, or the
// paper's whole plan; resumable, shardable and parallel over runs.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "ppo_tracking/control/argument.hpp"
#include "ppo_tracking/experiment.hpp"
#include "ppo_tracking/training/training_sweep.hpp"
#include "support/command_line.hpp"

using namespace ppo_tracking;

namespace {

std::string duration(double seconds) {
  if (!std::isfinite(seconds)) return "?";
  char text[32];
  const long s = std::lround(seconds);
  if (s >= 3600)
    std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else
    std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  return text;
}

void printProgress(const SweepProgress& p) {
  std::printf(
      "[%s %s run %02d] episode %d/%d  train %.4g  eval %.4g  best %.4g  | %.0f epochs/s  "
      "run ETA %s | sweep %d/%d runs done, ETA %s\n",
      p.job->experiment.c_str(), p.job->argument.c_str(), p.job->run, p.episode, p.episodes,
      p.training_reward, p.evaluation_reward, p.best_evaluation, p.epochs_per_second,
      duration(p.run_eta_seconds).c_str(), p.runs_done, p.runs_total,
      duration(p.sweep_eta_seconds).c_str());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  return runTool("train", [&] {
    CommandLine cli("train",
                    "Trains PPO runs of the paper's protocol. Finished runs are skipped, "
                    "interrupted runs resume from their checkpoint.");
    cli.option("experiment", "smooth", "experiment name (ignored with --plan)")
        .option("arguments", "RPPO1",
                "comma-separated argument layouts: CPPO, GPPO<N>, RPPO<N>, SPPO<N>")
        .option("plan", "",
                "'paper': every row of the paper's three tables; 'beyond': the rows beyond "
                "the paper (SPPO, robust training)")
        .option("runs", "", "runs per row (default: training.runs of the PPO config)")
        .option("first-run", "0", "index of the first run")
        .option("episodes", "", "episodes per run (default: training.episodes)")
        .option("evaluation-references", "",
                "evaluation references the best actor is chosen by (default: "
                "training.evaluation_references, 1 as in the paper)")
        .option("shard", "1/1", "i/n: train jobs i, i+n, i+2n, ... of the list")
        .option("jobs", "1", "runs trained in parallel (one thread each)")
        .option("config-dir", "",
                "folder with plant.yaml, ppo.yaml, experiments/ (default: the package's config)")
        .option("ppo-config", "", "PPO config YAML (default: <config-dir>/ppo.yaml)")
        .option("results", "results", "results folder");
    if (!cli.parse(argc, argv)) return 0;

    SweepOptions options;
    options.config_dir = cli.configDir();
    options.results_dir = cli.text("results");
    options.jobs = cli.integer("jobs");
    const std::string ppo_path =
        cli.text("ppo-config").empty() ? options.config_dir + "/ppo.yaml" : cli.text("ppo-config");
    options.config = loadPpoConfig(ppo_path);
    if (!cli.text("episodes").empty()) options.config.training.episodes = cli.integer("episodes");
    if (!cli.text("evaluation-references").empty())
      options.config.training.evaluation_references = cli.integer("evaluation-references");
    const int runs = cli.text("runs").empty() ? options.config.training.runs : cli.integer("runs");
    if (runs < 1 || options.config.training.episodes < 1 || options.jobs < 1 ||
        options.config.training.evaluation_references < 1)
      throw CommandLineError("--runs, --episodes, --jobs and --evaluation-references must be >= 1");

    std::vector<TrainingJob> jobs;
    if (!cli.text("plan").empty()) {
      try {
        jobs = plan(cli.text("plan"), runs);
      } catch (const std::invalid_argument& e) {
        throw CommandLineError(std::string("--plan: ") + e.what());
      }
    } else {
      for (int run = 0; run < runs; ++run)
        for (const std::string& argument : cli.list("arguments"))
          jobs.push_back({cli.text("experiment"), argument, cli.integer("first-run") + run});
    }
    const std::string shard = cli.text("shard");
    const auto slash = shard.find('/');
    if (slash == std::string::npos) throw CommandLineError("--shard: expected i/n, got " + shard);
    jobs = selectShard(jobs, parseInteger(shard.substr(0, slash), "--shard"),
                       parseInteger(shard.substr(slash + 1), "--shard"));

    for (const TrainingJob& job : jobs) {
      ArgumentLayout::parse(job.argument);
      Experiment::load(options.config_dir, job.experiment);
    }
    std::printf("train: %zu run(s) of %d episodes x %d epochs, %d in parallel, results in %s/\n",
                jobs.size(), options.config.training.episodes,
                options.config.training.epochs_per_episode, options.jobs,
                options.results_dir.c_str());
    std::fflush(stdout);
    runSweep(jobs, options, printProgress);
    std::printf("train: done\n");
    return 0;
  });
}
