#include "ppo_tracking/plant/domain_randomisation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../temporary_directory.hpp"
#include "../test_config_dir.hpp"
#include "ppo_tracking/experiment.hpp"
#include "ppo_tracking/io/config_section.hpp"

namespace ppo_tracking {
namespace {

DomainRandomisation ranges() {
  DomainRandomisation r;
  r.seed = 7;
  r.input_inertia_scale = {0.9, 1.1};
  r.output_damping_scale = {0.8, 1.2};
  r.measurement_noise = {0.0, 0.2};
  r.capacity_limit = Interval{30.0, 60.0};
  return r;
}

TEST(DomainRandomisation, DrawsInsideTheRangesAndDependsOnRunAndEpisodeOnly) {
  const DomainRandomisation r = ranges();
  double lowest = 2.0, highest = 0.0;
  for (int episode = 0; episode < 200; ++episode) {
    const PlantDisturbance d = r.draw(0, episode).disturbance;
    EXPECT_GE(d.input_inertia_scale, 0.9);
    EXPECT_LT(d.input_inertia_scale, 1.1);
    EXPECT_GE(d.output_damping_scale, 0.8);
    EXPECT_LT(d.output_damping_scale, 1.2);
    EXPECT_GE(d.measurement_noise, 0.0);
    EXPECT_LT(d.measurement_noise, 0.2);
    EXPECT_GE(d.capacity_limit, 30.0);
    EXPECT_LT(d.capacity_limit, 60.0);
    lowest = std::min(lowest, d.input_inertia_scale);
    highest = std::max(highest, d.input_inertia_scale);
  }
  EXPECT_LT(lowest, 0.92);
  EXPECT_GT(highest, 1.08);
  const EpisodePlant a = r.draw(3, 17);
  const EpisodePlant again = r.draw(3, 17);
  EXPECT_EQ(a.disturbance.input_inertia_scale, again.disturbance.input_inertia_scale);
  EXPECT_EQ(a.noise_seed, again.noise_seed);
  EXPECT_NE(a.disturbance.input_inertia_scale, r.draw(4, 17).disturbance.input_inertia_scale);
  EXPECT_NE(a.disturbance.input_inertia_scale, r.draw(3, 18).disturbance.input_inertia_scale);
  EXPECT_NE(a.noise_seed, r.draw(3, 18).noise_seed);
}

TEST(DomainRandomisation, OmittedRangesKeepTheNominalPlant) {
  DomainRandomisation r;
  r.seed = 7;
  const PlantDisturbance d = r.draw(1, 2).disturbance;
  EXPECT_EQ(d.input_inertia_scale, 1.0);
  EXPECT_EQ(d.output_damping_scale, 1.0);
  EXPECT_EQ(d.measurement_noise, 0.0);
  EXPECT_TRUE(std::isinf(d.capacity_limit));
}

TEST(DomainRandomisation, ShippedRobustExperimentsDeclareItAndThePaperOnesDoNot) {
  for (const char* name : {"smooth_robust", "discontinuities_robust"}) {
    const Experiment e = Experiment::load(testing::configDir(), name);
    ASSERT_TRUE(e.config().randomisation) << name;
    EXPECT_EQ(e.config().randomisation->input_inertia_scale.low, 0.9);
    EXPECT_TRUE(e.config().randomisation->capacity_limit);
  }
  for (const char* name : {"smooth", "discontinuities", "offsets"})
    EXPECT_FALSE(Experiment::load(testing::configDir(), name).config().randomisation) << name;
  // Same references as the nominal experiment: the rows are scored on the same work.
  const auto robust = Experiment::load(testing::configDir(), "smooth_robust").testReferences();
  const auto nominal = Experiment::load(testing::configDir(), "smooth").testReferences();
  ASSERT_EQ(robust.size(), nominal.size());
  EXPECT_EQ(robust[5].at(40), nominal[5].at(40));
}

std::string experimentWith(const std::string& randomisation) {
  return "experiment:\n  name: x\n  reference:\n    class: smooth\n    steps: 10\n    knots: 4\n"
         "    knot_amplitude: 1.0\n    offsets: [209.0]\n  reward_beta: 0.0\n  lag:\n"
         "    enabled: false\n    cutoff_frequency: 100.0\n  seeds:\n    training: 1\n"
         "    evaluation: 2\n    test: 3\n  training_references: 2\n  test_references: 2\n"
         "  randomisation:\n" +
         randomisation;
}

void expectConfigError(const std::string& randomisation, const std::string& message) {
  TemporaryDirectory dir;
  const std::string path = dir.write("x.yaml", experimentWith(randomisation));
  try {
    loadExperimentConfig(path);
    FAIL() << "accepted " << randomisation;
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find(message), std::string::npos) << error.what();
  }
}

TEST(DomainRandomisation, BadRangesAndSeedsAreErrorsNamingTheKey) {
  expectConfigError("    seed: 9\n    input_inertia_scale: [1.1, 0.9]\n",
                    "randomisation.input_inertia_scale");
  expectConfigError("    seed: 9\n    measurement_noise: [0.1]\n",
                    "randomisation.measurement_noise");
  expectConfigError("    seed: 2\n", "randomisation.seed");
  expectConfigError("    seed: 9\n    inertia: [1.0, 1.1]\n", "randomisation.inertia: unknown key");
}

}  // namespace
}  // namespace ppo_tracking
