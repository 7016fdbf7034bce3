#include "ppo_tracking/training/training_sweep.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "ppo_tracking/experiment.hpp"
#include "ppo_tracking/io/atomic_file.hpp"
#include "ppo_tracking/io/config_section.hpp"
#include "ppo_tracking/ppo/dispatch_target.hpp"
#include "ppo_tracking/reference/reference_classes.hpp"
#include "ppo_tracking/training/run_files.hpp"
#include "ppo_tracking/training/training_run.hpp"

namespace ppo_tracking {

namespace {

struct PlanRow {
  std::string experiment;
  std::vector<std::string> arguments;
  int max_runs = kMaxRunIndex + 1;  // a row with fewer runs than the plan's
};

// Run-major order: every row gets its first runs before any row gets more.
std::vector<TrainingJob> runMajor(const std::vector<PlanRow>& rows, int runs) {
  std::vector<TrainingJob> jobs;
  for (int run = 0; run < runs; ++run)
    for (const PlanRow& row : rows)
      if (run < row.max_runs)
        for (const auto& argument : row.arguments) jobs.push_back({row.experiment, argument, run});
  return jobs;
}

}  // namespace

std::vector<TrainingJob> paperPlan(int runs) {
  return runMajor({{"smooth", {"CPPO", "GPPO1", "RPPO1"}},
                   {"discontinuities", {"CPPO", "GPPO1", "GPPO3", "RPPO1", "RPPO3"}},
                   {"offsets", {"CPPO", "GPPO1", "RPPO1"}}},
                  runs);
}

std::vector<TrainingJob> beyondPlan(int runs) {
  return runMajor({{"smooth", {"SPPO1"}},
                   {"offsets", {"SPPO1"}},
                   {"discontinuities", {"SPPO3"}},
                   {"smooth_robust", {"RPPO1"}},
                   {"discontinuities_robust", {"RPPO3"}}},
                  runs);
}

std::vector<TrainingJob> compliantPlan(int runs) {
  const std::vector<std::string> preview = {"CPPO", "GPPO3", "RPPO1", "RPPO3", "RPPO5", "SPPO3"};
  return runMajor({{"compliant_discontinuities", preview},
                   {"compliant_smooth", preview},
                   {"compliant_discontinuities_robust", {"RPPO3"}},
                   {"compliant_offsets", {"CPPO", "RPPO1", "SPPO1"}, kCompliantOffsetsRuns}},
                  runs);
}

std::vector<TrainingJob> plan(const std::string& name, int runs) {
  if (name == "paper") return paperPlan(runs);
  if (name == "beyond") return beyondPlan(runs);
  if (name == "compliant") return compliantPlan(runs);
  throw std::invalid_argument("unknown plan '" + name + "' (paper, beyond, compliant)");
}

std::vector<TrainingJob> selectShard(const std::vector<TrainingJob>& jobs, int shard, int shards) {
  if (shards < 1 || shard < 1 || shard > shards)
    throw std::invalid_argument("shard must be i/n with 1 <= i <= n");
  std::vector<TrainingJob> selected;
  for (std::size_t i = shard - 1; i < jobs.size(); i += shards) selected.push_back(jobs[i]);
  return selected;
}

EpisodePlayer headlessPlayer() {
  return {[](TrainingRun& run) { run.trainEpisode(); },
          [](const TrainingRun& run) { return run.testRewards(); }};
}

namespace {

// A run's config.yaml: the plant and experiment files and the PPO config.
constexpr std::size_t kMaxRunConfigBytes = 3 * kMaxConfigFileBytes;

void requireSameConfig(const RunFiles& files, const std::string& config, const std::string& what) {
  if (!std::filesystem::exists(files.config())) return;
  const std::vector<std::string> differences =
      configDifferences(readFile(files.config(), kMaxRunConfigBytes), config);
  if (differences.empty()) return;
  std::string keys;
  for (const std::string& key : differences) keys += (keys.empty() ? "" : ", ") + key;
  throw std::runtime_error(files.directory + ": " + what + " (" + keys +
                           " differ from its config.yaml); restore the run's config or train "
                           "into another results folder");
}

std::string firstNonFinite(const Eigen::VectorXf& values, const std::string& what) {
  for (Eigen::Index i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      return what + " parameter " + std::to_string(i) + " is " + std::to_string(values[i]);
  return "";
}

// A diverged run (a learning rate too large, say) stops with a named error
// instead of writing NaN weights and rewards.
void requireFinite(const TrainingRun& run) {
  const CurvePoint& point = run.curve().back();
  std::string what;
  if (!std::isfinite(point.training_reward))
    what = "training reward " + std::to_string(point.training_reward);
  else if (!std::isnan(point.evaluation_reward) && !std::isfinite(point.evaluation_reward))
    what = "evaluation reward " + std::to_string(point.evaluation_reward);
  if (what.empty()) {
    const PolicyWeights weights = run.currentWeights();
    what = firstNonFinite(weights.actor.parameters(), "actor");
    if (what.empty() && !std::isfinite(weights.log_std))
      what = "log_std " + std::to_string(weights.log_std);
    if (what.empty()) what = firstNonFinite(weights.critic.parameters(), "critic");
  }
  if (!what.empty())
    throw std::runtime_error("training diverged in episode " + std::to_string(point.episode) +
                             ": " + what +
                             " (learning rates too large?); the last checkpoint is kept");
}

}  // namespace

void trainRun(const TrainingJob& job, const SweepOptions& options,
              const std::function<void(int, const TrainingRun&)>& after_episode,
              const EpisodePlayer& player) {
  const Experiment experiment = Experiment::load(options.config_dir, job.experiment);
  const ArgumentLayout layout =
      ArgumentLayout::parse(job.argument, experiment.plant().operating_point);
  const RunFiles files(
      runDirectory(options.results_dir, experiment.name(), layout.name(), job.run));
  const RunFolderLock lock(files.directory);
  removeTemporaries(files.directory);
  const ReferenceConfig& reference = experiment.config().reference;
  const std::string config = describeConfig(
      readFile(options.config_dir + "/plant.yaml", kMaxConfigFileBytes),
      readFile(experiment.config().source_path, kMaxConfigFileBytes), options.config,
      reference.class_name == "csv" ? readFile(reference.csv_path, CsvReference::kMaxCsvFileBytes)
                                    : std::string());
  if (files.finished()) {
    requireSameConfig(files, config, "was finished with another config");
    std::filesystem::remove(files.checkpoint());  // left by a kill before the final remove
    return;
  }

  const auto start = std::chrono::steady_clock::now();
  TrainingRun run(experiment, layout, options.config, job.run);
  if (std::filesystem::exists(files.checkpoint())) {
    requireSameConfig(files, config, "cannot resume with another config");
    const std::string warning = run.loadCheckpoint(files.checkpoint());
    if (!warning.empty()) std::cerr << "warning: " << warning << "\n";
  }
  writeFileAtomically(files.config(), config);
  const TrainingProtocol& protocol = options.config.training;
  int checkpointed = run.episodesDone();
  // curve.csv holds the checkpoint's rows (a kill's rows past it go), then
  // gets the rows up to each evaluation when it happens.
  std::size_t curve_rows = 0;
  const auto rewriteCurve = [&] {
    writeCurve(files.curve(), run.curve());
    curve_rows = run.curve().size();
  };
  rewriteCurve();
  const auto checkpoint = [&] {
    run.saveCheckpoint(files.checkpoint());
    rewriteCurve();
    checkpointed = run.episodesDone();
  };
  while (!run.trainingDone()) {
    try {
      player.train_episode(run);
    } catch (...) {
      // A failed episode (a node of the graph died) leaves the run as the
      // previous one did, unless only its evaluation failed: keep every
      // finished episode for the resume.
      if (run.episodesDone() > checkpointed && !run.evaluationDue()) checkpoint();
      throw;
    }
    requireFinite(run);  // before a checkpoint: the last one saved stays the last good one
    const int episode = run.episodesDone();
    if (episode % protocol.checkpoint_period == 0 && !run.trainingDone()) {
      checkpoint();
    } else if (!std::isnan(run.curve().back().evaluation_reward)) {
      appendCurve(files.curve(), run.curve(), curve_rows);
      curve_rows = run.curve().size();
    }
    after_episode(episode, run);
  }

  rewriteCurve();
  writeWeightsFile(files.bestWeights(), run.bestWeights());
  writeWeightsFile(files.lastWeights(), run.currentWeights());
  RunSummary summary;
  summary.experiment = experiment.name();
  summary.argument = layout.name();
  summary.run = job.run;
  summary.episodes = run.episodesDone();
  summary.epochs = run.epochs();
  summary.untrained_evaluation = run.untrainedEvaluation();
  summary.best_episode = run.bestEpisode();
  summary.best_evaluation = run.bestEvaluation();
  summary.test_rewards = player.test_rewards(run);
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary.dispatch_target = dispatchTarget();
  writeRunSummary(files.test(), summary);
  std::filesystem::remove(files.checkpoint());
}

void runSweep(const std::vector<TrainingJob>& jobs, const SweepOptions& options,
              const std::function<void(const SweepProgress&)>& report) {
  if (options.jobs < 1 || options.jobs > kMaxJobs)
    throw std::invalid_argument("jobs: " + std::to_string(options.jobs) +
                                " runs in parallel, expected 1 to " + std::to_string(kMaxJobs));
  // Two workers on one run folder would train it twice and remove each
  // other's temporaries.
  std::set<std::string> folders;
  for (const TrainingJob& job : jobs)
    if (!folders
             .insert(runDirectory(options.results_dir,
                                  Experiment::load(options.config_dir, job.experiment).name(),
                                  job.argument, job.run))
             .second)
      throw std::invalid_argument(job.experiment + " " + job.argument + " run " +
                                  std::to_string(job.run) + " is listed twice");
  using Clock = std::chrono::steady_clock;
  const auto seconds_since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };
  const auto start = Clock::now();
  const TrainingProtocol& protocol = options.config.training;
  const long episodes = protocol.episodes;
  std::atomic<std::size_t> next{0};
  std::atomic<long> played{0};  // episodes trained by this sweep
  std::atomic<long> remaining{static_cast<long>(jobs.size()) * episodes};
  std::atomic<int> runs_done{0};
  std::mutex report_mutex;
  std::vector<std::string> errors;

  const auto worker = [&] {
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      const TrainingJob& job = jobs[i];
      const auto run_start = Clock::now();
      int resumed_at = -1;
      try {
        trainRun(job, options, [&](int episode, const TrainingRun& run) {
          if (resumed_at < 0) {
            resumed_at = episode - 1;
            remaining -= resumed_at;
          }
          ++played;
          --remaining;
          if (episode % protocol.progress_period != 0 && episode != episodes) return;
          const double run_rate = (episode - resumed_at) / seconds_since(run_start);
          const double sweep_rate = played / seconds_since(start);
          double evaluation = std::nan("");
          for (auto it = run.curve().rbegin(); it != run.curve().rend(); ++it)
            if (!std::isnan(it->evaluation_reward)) {
              evaluation = it->evaluation_reward;
              break;
            }
          const SweepProgress progress{&job,
                                       episode,
                                       static_cast<int>(episodes),
                                       run.curve().back().training_reward,
                                       evaluation,
                                       run.bestEvaluation(),
                                       run_rate * protocol.epochs_per_episode,
                                       (episodes - episode) / run_rate,
                                       runs_done,
                                       static_cast<int>(jobs.size()),
                                       remaining / sweep_rate};
          std::lock_guard<std::mutex> lock(report_mutex);
          report(progress);
        });
        if (resumed_at < 0) remaining -= episodes;  // finished before this sweep
      } catch (const std::exception& error) {
        std::lock_guard<std::mutex> lock(report_mutex);
        errors.push_back(job.experiment + " " + job.argument + " run " + std::to_string(job.run) +
                         ": " + error.what());
      }
      ++runs_done;
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < options.jobs; ++t) threads.emplace_back(worker);
  for (auto& thread : threads) thread.join();
  if (!errors.empty()) {
    std::string message = std::to_string(errors.size()) + " run(s) failed:";
    for (const auto& e : errors) message += "\n  " + e;
    throw std::runtime_error(message);
  }
}

}  // namespace ppo_tracking
