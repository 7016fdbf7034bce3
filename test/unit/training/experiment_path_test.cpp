// An experiment given as a YAML path trains like a named one: its files go
// under the experiment's `name`, and its run records the file it came from.
#include <gtest/gtest.h>

#include <filesystem>

#include "../temporary_directory.hpp"
#include "../test_config_dir.hpp"
#include "ppo_tracking/io/atomic_file.hpp"
#include "ppo_tracking/io/config_section.hpp"
#include "ppo_tracking/ppo/dispatch_target.hpp"
#include "ppo_tracking/training/run_files.hpp"
#include "ppo_tracking/training/training_sweep.hpp"

namespace ppo_tracking {
namespace {

// The shipped smooth experiment under another name, in a folder of its own.
std::string myExperiment(const TemporaryDirectory& dir, const std::string& name) {
  std::string text = fileText(testing::configDir() + "/experiments/smooth.yaml");
  text.replace(text.find("name: smooth"), 12, "name: " + name);
  std::filesystem::create_directories(dir.path("mine"));
  return dir.write("mine/my.yaml", text);
}

TEST(ExperimentPath, TrainsIntoTheFolderOfItsName) {
  TemporaryDirectory dir;
  const std::string path = myExperiment(dir, "my_profile");
  SweepOptions options;
  options.config_dir = testing::configDir();
  options.results_dir = dir.path("results");
  options.config =
      loadPpoConfig(std::string(PPO_TRACKING_TEST_CONFIG_DIR) + "/../test/ros/ppo_tiny.yaml");
  options.config.training.episodes = 2;
  runSweep({{path, "RPPO1", 0}}, options, [](const SweepProgress&) {});

  const RunFiles files(runDirectory(options.results_dir, "my_profile", "RPPO1", 0));
  ASSERT_TRUE(files.finished()) << files.test();
  EXPECT_NE(fileText(files.test()).find("\"experiment\": \"my_profile\""), std::string::npos);
  EXPECT_NE(fileText(files.test()).find("\"dispatch_target\": \"" + dispatchTarget() + "\""),
            std::string::npos);
  EXPECT_NE(fileText(files.config()).find("name: my_profile"), std::string::npos);
  EXPECT_NE(fileText(files.curve()).find("\n2,"), std::string::npos) << fileText(files.curve());
}

TEST(ExperimentPath, NameMustBeAPlainName) {
  for (const char* bad : {"../up", "a/b", "..", ".hidden", "with space"}) {
    TemporaryDirectory dir;
    const std::string path = myExperiment(dir, std::string("'") + bad + "'");
    try {
      Experiment::load(testing::configDir(), path);
      FAIL() << "accepted name " << bad;
    } catch (const ConfigError& error) {
      EXPECT_NE(std::string(error.what())
                    .find("experiment.name: '" + std::string(bad) + "' is not a plain name"),
                std::string::npos)
          << error.what();
    }
  }
}

}  // namespace
}  // namespace ppo_tracking
