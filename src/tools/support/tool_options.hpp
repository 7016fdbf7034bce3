#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "ppo_tracking/training/training_sweep.hpp"

namespace ppo_tracking {

// The options of each tool, declared on its CLI::App with help text and
// default (shown by --help).

struct FitPiGainsOptions {
  std::string experiment = "smooth";
  std::string config_dir;
  std::string output;
  bool quiet = false;
};
void declareOptions(CLI::App& app, FitPiGainsOptions& options);

struct EvaluateOptions {
  std::string experiment = "smooth";
  std::string config_dir;
  std::string pi_gains;
  std::string oracle_horizons = "1";
  std::string policies;
  std::string robustness;
  std::string output;
};
void declareOptions(CLI::App& app, EvaluateOptions& options);

struct TraceOptions {
  std::string experiment = "smooth";
  std::string config_dir;
  int reference = 0;
  std::string pi_gains;
  std::string oracle_horizons;
  std::string policies;
  std::string output;
};
void declareOptions(CLI::App& app, TraceOptions& options);

struct TrainOptions {
  std::string experiment = "smooth";
  std::string arguments = "RPPO1";
  std::string plan;
  int runs = 0;  // 0: training.runs of the PPO config
  int first_run = 0;
  int episodes = 0;  // 0: training.episodes of the PPO config
  std::string shard = "1/1";
  int jobs = 1;
  std::string config_dir;
  std::string ppo_config;
  std::string results = "results";
};
void declareOptions(CLI::App& app, TrainOptions& options);

// The runs --plan or --experiment, --arguments, --first-run and `runs`
// name, before --shard. Run indices stay in [0, kMaxRunIndex]; an argument
// layout named twice is an error (two writers of one run folder).
std::vector<TrainingJob> trainingJobs(const TrainOptions& options, int runs);

}  // namespace ppo_tracking
