#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "ppo_tracking/training/training_sweep.hpp"

namespace ppo_tracking {

// The options of each tool, declared on its CLI::App with help text and
// default (shown by --help).

// The machine's hardware threads, 1 to kMaxJobs.
int defaultJobs();

struct FitPiGainsOptions {
  std::string experiment = "smooth";
  std::string config_dir;
  std::string output;
  std::string error_reference = "current";  // or "next": PI+1
  bool conditional_integration = false;
  bool nonnegative_integral = false;
  bool quiet = false;
  int jobs = defaultJobs();
};
void declareOptions(CLI::App& app, FitPiGainsOptions& options);

// The controllers evaluate and trace compare (evaluation/controller_set.hpp).
struct ControllerRowOptions {
  std::string pi_gains;
  std::string oracle_horizons;
  std::string policies;
  std::vector<std::string> controllers;
  bool list_controllers = false;
};

struct EvaluateOptions : ControllerRowOptions {
  EvaluateOptions() { oracle_horizons = "1"; }
  std::string experiment = "smooth";
  std::string config_dir;
  std::string robustness;
  std::string output;
};
void declareOptions(CLI::App& app, EvaluateOptions& options);

struct TraceOptions : ControllerRowOptions {
  std::string experiment = "smooth";
  std::string config_dir;
  int reference = 0;
  std::string output;
};
void declareOptions(CLI::App& app, TraceOptions& options);

struct TrainOptions {
  std::string experiment = "smooth";
  std::string arguments = "RPPO1";
  std::string plan;
  int runs = 0;  // 0: training.runs of the PPO config
  int first_run = 0;
  int episodes = 0;               // 0: training.episodes of the PPO config
  int evaluation_references = 0;  // 0: training.evaluation_references of the PPO config
  std::string shard = "1/1";
  int jobs = 1;
  std::string config_dir;
  std::string ppo_config;
  std::string results = "results";
};
void declareOptions(CLI::App& app, TrainOptions& options);

struct BestActorStudyOptions {
  TrainOptions runs;  // the runs (no --plan, --jobs or --evaluation-references)
  std::string counts = "1,5,10";
};
void declareOptions(CLI::App& app, BestActorStudyOptions& options);
// The numbers K of --counts, each in 1..kMaxEvaluationReferences.
std::vector<int> parseStudyCounts(const std::string& text);

struct ExportPolicyOptions {
  std::string weights;
  std::string c;     // folder for <name>.h and <name>.c; empty: no C
  std::string onnx;  // model file; empty: no ONNX
  std::string npz;   // numpy archive of the weights; empty: none
  std::string name = "ppo_policy";
  std::string tanh = "rational";
};
void declareOptions(CLI::App& app, ExportPolicyOptions& options);

// The runs --plan or --experiment, --arguments, --first-run and `runs`
// name, before --shard. Run indices stay in [0, kMaxRunIndex]; an argument
// layout named twice is an error (two writers of one run folder).
std::vector<TrainingJob> trainingJobs(const TrainOptions& options, int runs);
// The jobs of --shard i/n among `jobs`.
std::vector<TrainingJob> shardOf(const std::vector<TrainingJob>& jobs, const std::string& shard);

}  // namespace ppo_tracking
