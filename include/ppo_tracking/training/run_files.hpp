#pragma once

#include <string>
#include <vector>

#include "ppo_tracking/training/ppo_config.hpp"
#include "ppo_tracking/training/training_run.hpp"

namespace ppo_tracking {

// The files of one run, in results/<experiment>/<ARGUMENT>/run_<NN>/.
struct RunFiles {
  explicit RunFiles(std::string directory) : directory(std::move(directory)) {}

  std::string directory;
  std::string curve() const { return directory + "/curve.csv"; }
  std::string test() const { return directory + "/test.json"; }
  std::string bestWeights() const { return directory + "/best.weights"; }
  std::string lastWeights() const { return directory + "/last.weights"; }
  std::string config() const { return directory + "/config.yaml"; }
  std::string checkpoint() const { return directory + "/checkpoint.bin"; }

  // A run is finished once its test results exist (written last).
  bool finished() const;
};

// One writer per run folder: an advisory lock (flock) on its writer.lock,
// held while this object lives and released when its process ends, however
// it ends. A second writer, in this process or another, gets
// std::runtime_error naming the holder's PID. Creates the folder.
class RunFolderLock {
 public:
  explicit RunFolderLock(const std::string& directory);
  ~RunFolderLock();
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;

 private:
  int fd_;
};

std::string runDirectory(const std::string& results, const std::string& experiment,
                         const std::string& argument, int run);

// curve.csv: episode,training_reward,evaluation_reward (empty when not
// evaluated), written whole through writeFileAtomically.
void writeCurve(const std::string& path, const std::vector<CurvePoint>& curve);

// Appends the rows of curve[from...] to a curve.csv that writeCurve wrote
// with curve[0, from) and syncs them (appendDurably): a row in one write,
// so a kill leaves whole rows, at worst a last one cut short, which the
// resume's writeCurve replaces.
void appendCurve(const std::string& path, const std::vector<CurvePoint>& curve, std::size_t from);

struct RunSummary {
  std::string experiment;
  std::string argument;
  int run = 0;
  int episodes = 0;
  long epochs = 0;
  double untrained_evaluation = 0.0;
  int best_episode = 0;
  double best_evaluation = 0.0;
  double seconds = 0.0;
  // dispatchTarget() of the process that finished the run: the float
  // kernels its last episodes and its test ran on.
  std::string dispatch_target;
  std::vector<double> test_rewards;
};

void writeRunSummary(const std::string& path, const RunSummary& summary);

// The configuration a run used, as YAML: the plant and experiment files as
// loaded, the PPO hyper-parameters and protocol from the structs (so
// command-line overrides are recorded too) and, for a csv reference, the
// content hash of its profile `csv_profile` (data_files.csv_path: a changed
// profile is another config; none when empty).
std::string describeConfig(const std::string& plant_yaml, const std::string& experiment_yaml,
                           const PpoConfig& config, const std::string& csv_profile);

// The key paths ("ppo.actor_learning_rate", "training.seed") whose values
// differ between two configs of describeConfig, or that only one holds (an
// optional key of the PPO config left out holds its default, as when
// loaded); comments and layout do not count. Throws std::runtime_error for an
// unreadable one.
std::vector<std::string> configDifferences(const std::string& old_config,
                                           const std::string& new_config);

}  // namespace ppo_tracking
