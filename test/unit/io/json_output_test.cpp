// The JSON result files (nlohmann-json): their layout, which
// scripts/result_files.py and the trainer equality test read, and numbers
// that read back to the same double.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "../temporary_directory.hpp"
#include "ppo_tracking/evaluation/evaluation.hpp"
#include "ppo_tracking/io/atomic_file.hpp"
#include "ppo_tracking/training/run_files.hpp"

namespace ppo_tracking {
namespace {

TEST(JsonOutput, ResultTableLayout) {
  const std::string text = resultTableJson("smooth", {{"oracle1", {-0.5, -1.25}, 1}});
  EXPECT_EQ(text,
            "{\"experiment\": \"smooth\", \"rows\": [{\"controller\": \"oracle1\", \"runs\": 1, "
            "\"mean\": -0.875, \"std\": 0.375, \"episodic_rewards\": [-0.5, -1.25]}]}\n");
}

TEST(JsonOutput, NumbersReadBackExactlyAndNonFiniteBecomeNull) {
  const std::vector<double> rewards{0.1, -1.0 / 3.0, 1e-300, 12345678.901234567};
  const auto table = nlohmann::json::parse(resultTableJson("x", {{"a", rewards, 2}}));
  const auto& row = table["rows"][0];
  EXPECT_EQ(row["runs"], 2);
  EXPECT_EQ(row["episodic_rewards"].get<std::vector<double>>(), rewards);

  TemporaryDirectory dir;
  RunSummary summary;
  summary.experiment = "smooth";
  summary.argument = "RPPO1";
  summary.untrained_evaluation = std::numeric_limits<double>::quiet_NaN();
  summary.dispatch_target = "avx2/hsw";
  summary.test_rewards = {-2.0};
  writeRunSummary(dir.path("test.json"), summary);
  const std::string written = fileText(dir.path("test.json"));
  EXPECT_NE(written.find("\"untrained_evaluation_reward\": null, "), std::string::npos) << written;
  EXPECT_NE(written.find("\"seconds\": 0.0, \"dispatch_target\": \"avx2/hsw\", "),
            std::string::npos)
      << written;
  EXPECT_TRUE(nlohmann::json::parse(written)["untrained_evaluation_reward"].is_null());
}

TEST(JsonOutput, TextIsEscaped) {
  const auto table = nlohmann::json::parse(resultTableJson("q\"uote\\d\n", {}));
  EXPECT_EQ(table["experiment"], "q\"uote\\d\n");
  EXPECT_EQ(table["rows"].size(), 0u);
}

}  // namespace
}  // namespace ppo_tracking
