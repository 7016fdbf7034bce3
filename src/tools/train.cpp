// Trains PPO agents headless: one experiment and argument layouts, or the
// paper's whole plan; resumable, shardable and parallel over runs.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "ppo_tracking/control/argument.hpp"
#include "ppo_tracking/experiment.hpp"
#include "ppo_tracking/training/training_sweep.hpp"
#include "support/command_line.hpp"
#include "support/tool_options.hpp"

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
  CLI::App app{"", "train"};
  TrainOptions o;
  declareOptions(app, o);
  return runTool(app, argc, argv, [&] {
    SweepOptions options;
    options.config_dir = configDirOrPackage(o.config_dir);
    options.results_dir = o.results;
    options.jobs = o.jobs;
    options.config =
        loadPpoConfig(o.ppo_config.empty() ? options.config_dir + "/ppo.yaml" : o.ppo_config);
    if (o.episodes > 0) options.config.training.episodes = o.episodes;
    if (o.evaluation_references > 0)
      options.config.training.evaluation_references = o.evaluation_references;
    const int runs = o.runs > 0 ? o.runs : options.config.training.runs;

    const std::vector<TrainingJob> jobs = shardOf(trainingJobs(o, runs), o.shard);
    for (const TrainingJob& job : jobs) Experiment::load(options.config_dir, job.experiment);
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
