// What keeps a run's files trustworthy: a resume with another config is
// refused naming the keys, a diverged training stops with a named error and
// keeps its last good checkpoint, temporaries of killed writes and a stray
// checkpoint of a finished run are cleaned up.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "../temporary_directory.hpp"
#include "../test_config_dir.hpp"
#include "ppo_tracking/io/atomic_file.hpp"
#include "ppo_tracking/io/config_section.hpp"
#include "ppo_tracking/training/run_files.hpp"
#include "ppo_tracking/training/training_sweep.hpp"

namespace ppo_tracking {
namespace {

PpoConfig tinyConfig() {
  PpoConfig c = loadPpoConfig(testing::configDir() + "/ppo.yaml");
  c.agent.actor_hidden_sizes = {8};
  c.agent.critic_hidden_sizes = {8};
  c.training.episodes = 4;
  c.training.epochs_per_episode = 1;
  c.training.evaluation_period = 2;
  c.training.checkpoint_period = 1;
  return c;
}

struct Killed {};

class RunSafety : public ::testing::Test {
 protected:
  RunSafety() {
    options_.config_dir = testing::configDir();
    options_.results_dir = directory_.path("results");
    options_.config = tinyConfig();
  }

  // Trains until episode `episodes`, then "kills" the run.
  void trainUntilKilled(int episodes) {
    EXPECT_THROW(trainRun(job_, options_,
                          [&](int episode, const TrainingRun&) {
                            if (episode == episodes) throw Killed{};
                          }),
                 Killed);
  }

  TemporaryDirectory directory_;
  SweepOptions options_;
  const TrainingJob job_{"smooth", "RPPO1", 0};
  const RunFiles files_{runDirectory(directory_.path("results"), "smooth", "RPPO1", 0)};
};

TEST_F(RunSafety, ResumeWithAnotherConfigIsRefusedNamingTheKeys) {
  trainUntilKilled(2);
  const std::string checkpoint = readFile(files_.checkpoint());
  const std::string config = readFile(files_.config());
  options_.config.agent.actor_learning_rate *= 2.0;
  options_.config.training.seed += 1;
  try {
    trainRun(job_, options_, [](int, const TrainingRun&) {});
    FAIL() << "resumed with another config";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("ppo.actor_learning_rate"), std::string::npos) << message;
    EXPECT_NE(message.find("training.seed"), std::string::npos) << message;
    EXPECT_EQ(message.find("critic_learning_rate"), std::string::npos) << message;
  }
  EXPECT_EQ(readFile(files_.config()), config);  // not rewritten
  EXPECT_EQ(readFile(files_.checkpoint()), checkpoint);
  options_.config = tinyConfig();  // the run's own config resumes
  trainRun(job_, options_, [](int, const TrainingRun&) {});
  EXPECT_TRUE(files_.finished());
}

TEST_F(RunSafety, ConfigDifferencesIgnoreCommentsAndLayout) {
  EXPECT_TRUE(
      configDifferences("a:\n  b: 1  # one\n  c: [1, 2]\n", "a:\n  b: 1\n  c: [1,2]\n").empty());
  EXPECT_EQ(configDifferences("a:\n  b: 1\n", "a:\n  b: 2\n  d: 3\n"),
            (std::vector<std::string>{"a.b", "a.d"}));
}

TEST_F(RunSafety, DivergedTrainingStopsNamingTheValueAndKeepsTheLastCheckpoint) {
  trainUntilKilled(2);
  const std::string checkpoint = readFile(files_.checkpoint());
  const EpisodePlayer diverging{
      [](TrainingRun& run) { run.endEpisode(std::numeric_limits<double>::quiet_NaN()); },
      [](const TrainingRun&) { return std::vector<double>{}; }};
  try {
    trainRun(
        job_, options_, [](int, const TrainingRun&) {}, diverging);
    FAIL() << "a NaN training reward passed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("training diverged in episode 3: training reward nan"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(readFile(files_.checkpoint()), checkpoint);
  EXPECT_FALSE(files_.finished());
}

TEST_F(RunSafety, LearningRatesBeyondOneAreConfigErrors) {
  TemporaryDirectory dir;
  std::string text = readFile(testing::configDir() + "/ppo.yaml");
  const std::string key = "actor_learning_rate: ";
  const auto at = text.find(key) + key.size();
  text.replace(at, text.find('\n', at) - at, "1e308");
  try {
    loadPpoConfig(dir.write("ppo.yaml", text));
    FAIL() << "learning rate 1e308 accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("actor_learning_rate"), std::string::npos) << e.what();
  }
}

TEST_F(RunSafety, ResumeRemovesTemporariesOfKilledWrites) {
  trainUntilKilled(2);
  const std::string temporary = files_.checkpoint() + ".tmp.12345.7";
  writeFileAtomically(temporary, "half a checkpoint");
  trainRun(job_, options_, [](int, const TrainingRun&) {});
  EXPECT_FALSE(std::filesystem::exists(temporary));
  EXPECT_TRUE(files_.finished());
}

TEST_F(RunSafety, FinishedRunLosesAStrayCheckpoint) {
  trainRun(job_, options_, [](int, const TrainingRun&) {});
  ASSERT_TRUE(files_.finished());
  const std::string test_json = readFile(files_.test());
  writeFileAtomically(files_.checkpoint(), "left by a kill before the final remove");
  trainRun(job_, options_, [](int, const TrainingRun&) {});
  EXPECT_FALSE(std::filesystem::exists(files_.checkpoint()));
  EXPECT_EQ(readFile(files_.test()), test_json);
}

TEST_F(RunSafety, SweepRefusesAJobListedTwice) {
  options_.jobs = 2;
  EXPECT_THROW(runSweep({job_, job_}, options_, [](const SweepProgress&) {}),
               std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(files_.directory));
}

TEST(AtomicFile, FailuresCarryTheSystemsReason) {
  TemporaryDirectory dir;
  const std::string file = dir.write("file", "x");
  try {
    writeFileAtomically(file + "/below", "y");  // a file as a folder
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("Not a directory"), std::string::npos) << e.what();
  }
  try {
    writeFileAtomically(dir.path(""), "y");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory, not a file"), std::string::npos)
        << e.what();
  }
  try {
    readFile(dir.path("missing"));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ppo_tracking
