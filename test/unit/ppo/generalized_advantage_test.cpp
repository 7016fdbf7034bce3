#include "ppo_tracking/ppo/generalized_advantage.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace ppo_tracking {
namespace {

TEST(GeneralizedAdvantageTest, LambdaZeroIsTheOneStepTdError) {
  const std::vector<double> deltas = {0.5, -1.0, 2.0, 0.25};
  const std::vector<std::uint8_t> continues = {1, 1, 1, 0};
  std::vector<double> advantages(4);
  generalizedAdvantage(deltas.data(), continues.data(), 4, 0.7 * 0.0, advantages.data());
  EXPECT_EQ(advantages, deltas);
}

TEST(GeneralizedAdvantageTest, PositiveLambdaFollowsTheRecursionAndStopsAtEpisodeBoundaries) {
  // Two episodes: transitions 0-2, then 3-4.
  const double gl = 0.7 * 0.9;
  const std::vector<double> d = {1.0, -2.0, 0.5, 3.0, -1.0};
  const std::vector<std::uint8_t> continues = {1, 1, 0, 1, 0};
  std::vector<double> a(5);
  generalizedAdvantage(d.data(), continues.data(), 5, gl, a.data());
  const double a4 = -1.0, a3 = 3.0 + gl * a4;
  const double a2 = 0.5;  // the next transition belongs to another episode
  const double a1 = -2.0 + gl * a2, a0 = 1.0 + gl * a1;
  const std::vector<double> expected = {a0, a1, a2, a3, a4};
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(a[k], expected[k], 1e-15) << k;
}

}  // namespace
}  // namespace ppo_tracking
