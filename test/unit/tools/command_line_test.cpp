// The tools' options (src/tools/support, CLI11): names, defaults, and the
// errors of bad command lines.
#include <gtest/gtest.h>

#include <climits>

#include "support/command_line.hpp"
#include "support/tool_options.hpp"

namespace ppo_tracking {
namespace {

template <typename Options>
Options parsed(std::vector<const char*> args) {
  CLI::App app{"", "tool"};
  Options options;
  declareOptions(app, options);
  args.insert(args.begin(), "tool");
  parseCommandLine(app, static_cast<int>(args.size()), args.data());
  return options;
}

template <typename Options>
std::string parseError(std::vector<const char*> args) {
  try {
    parsed<Options>(std::move(args));
  } catch (const std::exception& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(CommandLine, DefaultsAndValues) {
  const FitPiGainsOptions defaults = parsed<FitPiGainsOptions>({});
  EXPECT_EQ(defaults.experiment, "smooth");
  EXPECT_EQ(defaults.output, "");
  EXPECT_FALSE(defaults.quiet);
  EXPECT_EQ(defaults.jobs, defaultJobs());
  EXPECT_GE(defaultJobs(), 1);
  EXPECT_LE(defaultJobs(), kMaxJobs);
  const FitPiGainsOptions given = parsed<FitPiGainsOptions>(
      {"--experiment", "a/b.yaml", "--output=g.yaml", "--quiet", "--jobs", "3"});
  EXPECT_EQ(given.experiment, "a/b.yaml");
  EXPECT_EQ(given.output, "g.yaml");
  EXPECT_TRUE(given.quiet);
  EXPECT_EQ(given.jobs, 3);
  const TrainOptions train = parsed<TrainOptions>({"--first-run", "3", "--jobs", "2"});
  EXPECT_EQ(train.first_run, 3);
  EXPECT_EQ(train.jobs, 2);
  EXPECT_EQ(train.arguments, "RPPO1");
  EXPECT_EQ(train.results, "results");
  EXPECT_EQ(parsed<EvaluateOptions>({}).oracle_horizons, "1");
}

TEST(CommandLine, HelpListsEveryOptionWithItsDefault) {
  CLI::App app{"", "train"};
  TrainOptions options;
  declareOptions(app, options);
  const std::string help = app.help();
  for (const char* expected :
       {"--experiment TEXT=smooth", "--arguments TEXT=RPPO1", "--plan", "--runs", "--first-run",
        "--episodes", "--shard TEXT=1/1", "--jobs INT:INT in [1 - 64]=1", "--config-dir",
        "--ppo-config", "--results TEXT=results"})
    EXPECT_NE(help.find(expected), std::string::npos) << expected << " in\n" << help;
}

TEST(CommandLine, OptionNameAsValueIsAnError) {
  EXPECT_EQ(parseError<FitPiGainsOptions>({"--output", "--quiet"}),
            "--output: got the option name '--quiet' as its value; give --output a value first");
  EXPECT_NE(parseError<EvaluateOptions>({"--policies=--output"}).find("option name '--output'"),
            std::string::npos);
  // A value that only looks like an option is a value.
  EXPECT_EQ(parsed<FitPiGainsOptions>({"--output", "-g.yaml"}).output, "-g.yaml");
}

TEST(CommandLine, UnknownOptionsMissingValuesAndBadNumbersAreErrors) {
  EXPECT_NE(parseError<TrainOptions>({"--epsiodes", "3"}).find("--epsiodes"), std::string::npos);
  EXPECT_NE(parseError<TrainOptions>({"--jobs"}).find("--jobs"), std::string::npos);
  EXPECT_NE(parseError<TrainOptions>({"--jobs", "two"}).find("--jobs"), std::string::npos);
  EXPECT_NE(parseError<TrainOptions>({"--jobs", "0"}).find("--jobs"), std::string::npos);
  EXPECT_NE(parseError<TraceOptions>({"--reference", "99999999999"}).find("--reference"),
            std::string::npos);
}

TEST(CommandLine, SizesAreCheckedAgainstTheirStatedLimits) {
  EXPECT_EQ(parseError<TrainOptions>({"--jobs", "0"}),
            "--jobs: Value 0 not in range 1 to " + std::to_string(kMaxJobs));
  EXPECT_EQ(parseError<TrainOptions>({"--jobs", "100000"}),
            "--jobs: Value 100000 not in range 1 to " + std::to_string(kMaxJobs));
  EXPECT_EQ(parsed<TrainOptions>({"--jobs", std::to_string(kMaxJobs).c_str()}).jobs, kMaxJobs);
  EXPECT_EQ(parseError<FitPiGainsOptions>({"--jobs", "0"}),
            "--jobs: Value 0 not in range 1 to " + std::to_string(kMaxJobs));
  EXPECT_NE(parseError<TrainOptions>({"--episodes", "0"}).find("not in range 1 to 100000000"),
            std::string::npos);
  EXPECT_NE(parseError<TrainOptions>({"--evaluation-references", "1000000000"})
                .find("not in range 1 to " + std::to_string(kMaxEvaluationReferences)),
            std::string::npos);
  EXPECT_EQ(parseStudyCounts("1,5," + std::to_string(kMaxEvaluationReferences)),
            (std::vector<int>{1, 5, kMaxEvaluationReferences}));
  try {
    parseStudyCounts("1,1000000000");
    FAIL() << "accepted a count of 10^9";
  } catch (const CommandLineError& error) {
    EXPECT_EQ(std::string(error.what()), "--counts: 1000000000 (expected 1 to " +
                                             std::to_string(kMaxEvaluationReferences) + ")");
  }
}

TEST(CommandLine, RunIndicesAreChecked) {
  EXPECT_NE(parseError<TrainOptions>({"--first-run", "-3"}).find("--first-run"), std::string::npos);
  EXPECT_NE(parseError<TrainOptions>({"--first-run", "2147483647"}).find("--first-run"),
            std::string::npos);
  TrainOptions options;
  options.first_run = kMaxRunIndex;
  EXPECT_EQ(trainingJobs(options, 1).back().run, kMaxRunIndex);
  try {
    trainingJobs(options, 2);
    FAIL() << "a run index past " << kMaxRunIndex;
  } catch (const CommandLineError& error) {
    EXPECT_NE(std::string(error.what()).find("run indices must stay in 0..1000000"),
              std::string::npos);
  }
  options.first_run = 0;
  EXPECT_THROW(trainingJobs(options, INT_MAX), CommandLineError);
  EXPECT_EQ(trainingJobs(options, 3).size(), 3u);
}

TEST(CommandLine, ArgumentListsMustBeNonEmptyAndDistinct) {
  TrainOptions options;
  options.arguments = "";
  EXPECT_THROW(trainingJobs(options, 1), CommandLineError);
  options.arguments = "RPPO1,";
  EXPECT_THROW(trainingJobs(options, 1), CommandLineError);
  options.arguments = "RPPO1,RPPO1";
  EXPECT_THROW(trainingJobs(options, 1), CommandLineError);
  options.arguments = "CPPO,RPPO1";
  const std::vector<TrainingJob> jobs = trainingJobs(options, 2);
  ASSERT_EQ(jobs.size(), 4u);
  EXPECT_EQ(jobs[3].argument, "RPPO1");
  EXPECT_EQ(jobs[3].run, 1);
  options.plan = "papers";
  EXPECT_THROW(trainingJobs(options, 1), CommandLineError);
}

TEST(CommandLine, OracleHorizonsHaveALimit) {
  EXPECT_EQ(parseOracleHorizons("0,1,3"), (std::vector<int>{0, 1, 3}));
  EXPECT_EQ(parseOracleHorizons(""), std::vector<int>{});
  EXPECT_EQ(parseOracleHorizons("50"), std::vector<int>{50});
  for (const char* bad : {"51", "1000", "-1", "1,,2", "x"})
    EXPECT_THROW(parseOracleHorizons(bad), CommandLineError) << bad;
}

TEST(CommandLine, ExportPolicyNeedsWeightsAndKnowsTwoTanhs) {
  const ExportPolicyOptions given = parsed<ExportPolicyOptions>({"--weights", "p.weights"});
  EXPECT_EQ(given.name, "ppo_policy");
  EXPECT_EQ(given.tanh, "rational");
  EXPECT_EQ(parsed<ExportPolicyOptions>({"--weights", "w", "--tanh", "libm"}).tanh, "libm");
  EXPECT_NE(parseError<ExportPolicyOptions>({}).find("--weights"), std::string::npos);
  EXPECT_NE(parseError<ExportPolicyOptions>({"--weights", "w", "--tanh", "tanhf"}).find("--tanh"),
            std::string::npos);
}

}  // namespace
}  // namespace ppo_tracking
