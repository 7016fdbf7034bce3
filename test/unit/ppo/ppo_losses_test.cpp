#include "ppo_tracking/ppo/ppo_losses.hpp"

#include <gtest/gtest.h>

#include "finite_difference.hpp"

namespace ppo_tracking {
namespace {

using Row = Eigen::MatrixXd;  // 1 x L
using Policy = GaussianPolicy<double>;

Row row(std::initializer_list<double> values) {
  Row r(1, values.size());
  int i = 0;
  for (double v : values) r(0, i++) = v;
  return r;
}

TEST(PpoLossesTest, GaussianLogProbabilityMatchesClosedFormAndDerivatives) {
  const double u = 23.0, mean = 20.5, log_std = std::log(3.0);
  const double sigma = 3.0;
  EXPECT_NEAR(
      Policy::logProbability(u, mean, log_std),
      std::log(std::exp(-0.5 * std::pow((u - mean) / sigma, 2)) / (sigma * std::sqrt(2 * M_PI))),
      1e-12);
  const auto f = [&](const Eigen::VectorXd& x) { return Policy::logProbability(u, x[0], x[1]); };
  const Eigen::VectorXd analytic =
      Eigen::Vector2d((u - mean) / (sigma * sigma), std::pow((u - mean) / sigma, 2) - 1);
  EXPECT_LT(relativeError(analytic, centralDifferences(f, Eigen::Vector2d(mean, log_std))), 1e-7);
  EXPECT_NEAR(Policy::entropy(log_std), 0.5 * std::log(2 * M_PI * M_E * sigma * sigma), 1e-12);
}

TEST(PpoLossesTest, CriticLossGradientMatchesFiniteDifferences) {
  const Row targets = row({-1.0, -0.2, -3.5, 0.0});
  const Row values = row({-0.5, -0.7, -1.0, -0.1});
  Row d_values(1, 4);
  const double loss = criticLoss<double>(values, targets, d_values);
  EXPECT_NEAR(loss, (0.25 + 0.25 + 6.25 + 0.01) / 4, 1e-12);
  const auto f = [&](const Eigen::VectorXd& v) {
    Row scratch(1, 4);
    return criticLoss<double>(v.transpose(), targets, scratch);
  };
  EXPECT_LT(relativeError(d_values.transpose(), centralDifferences(f, values.transpose())), 1e-7);
}

struct SurrogateCase {
  Row means = row({20.0, 18.0, 25.0, 21.0, 19.5, 22.0});
  double log_std = std::log(2.0);
  Row actions = row({21.0, 17.0, 22.0, 23.5, 19.0, 20.0});
  Row advantages = row({0.5, -0.3, 0.8, -1.2, 0.4, -0.6});
  Row old_log_probabilities;
  SurrogateSettings settings{0.1, 0.01};

  // Ratios away from the kinks at 1 -+ c, on both sides, so finite
  // differences see a smooth function.
  explicit SurrogateCase(std::initializer_list<double> ratios) {
    old_log_probabilities = Row(1, means.cols());
    int k = 0;
    for (double ratio : ratios) {
      old_log_probabilities(0, k) =
          Policy::logProbability(actions(0, k), means(0, k), log_std) - std::log(ratio);
      ++k;
    }
  }
  double loss(const Row& m, double s) const {
    Row scratch(1, m.cols());
    double scratch_log_std;
    return -clippedSurrogate<double>(m, s, actions, old_log_probabilities, advantages, settings,
                                     scratch, scratch_log_std)
                .objective;
  }
};

TEST(PpoLossesTest, ClippedSurrogateGradientMatchesFiniteDifferences) {
  const SurrogateCase c({0.95, 1.3, 1.5, 0.6, 1.04, 0.8});
  Row d_means(1, 6);
  double d_log_std;
  const auto statistics =
      clippedSurrogate<double>(c.means, c.log_std, c.actions, c.old_log_probabilities, c.advantages,
                               c.settings, d_means, d_log_std);
  EXPECT_NEAR(statistics.mean_ratio, (0.95 + 1.3 + 1.5 + 0.6 + 1.04 + 0.8) / 6, 1e-12);
  EXPECT_NEAR(statistics.clip_fraction, 4.0 / 6, 1e-12);
  EXPECT_NEAR(statistics.entropy, Policy::entropy(c.log_std), 1e-12);

  Eigen::VectorXd analytic(7);
  analytic << d_means.transpose(), d_log_std;
  Eigen::VectorXd x(7);
  x << c.means.transpose(), c.log_std;
  const auto f = [&](const Eigen::VectorXd& p) { return c.loss(p.head(6).transpose(), p[6]); };
  EXPECT_LT(relativeError(analytic, centralDifferences(f, x)), 1e-6);
}

TEST(PpoLossesTest, ClippedSurrogateObjectiveIsTheMeanOfTheMinimumPlusEntropy) {
  const SurrogateCase c({0.95, 1.3, 1.5, 0.6, 1.04, 0.8});
  const double ratios[] = {0.95, 1.3, 1.5, 0.6, 1.04, 0.8};
  double expected = 0;
  for (int k = 0; k < 6; ++k) {
    const double a = c.advantages(0, k);
    expected += std::min(ratios[k] * a, std::clamp(ratios[k], 0.9, 1.1) * a) / 6;
  }
  expected += 0.01 * Policy::entropy(c.log_std);
  EXPECT_NEAR(-c.loss(c.means, c.log_std), expected, 1e-12);
}

TEST(PpoLossesTest, SamplesWhereTheClipBindsGiveNoMeanGradient) {
  // Sample 0: A > 0, ratio 1.5 (binds). Sample 1: A < 0, ratio 0.6 (binds).
  // Sample 2: A > 0, ratio 0.6 and sample 3: A < 0, ratio 1.5 (unclipped term
  // is the minimum: gradient flows).
  SurrogateCase c({1.5, 0.6, 0.6, 1.5, 1.0, 1.0});
  c.advantages = row({0.5, -0.3, 0.8, -1.2, 0.4, -0.6});
  Row d_means(1, 6);
  double d_log_std;
  clippedSurrogate<double>(c.means, c.log_std, c.actions, c.old_log_probabilities, c.advantages,
                           c.settings, d_means, d_log_std);
  EXPECT_EQ(d_means(0, 0), 0.0);
  EXPECT_EQ(d_means(0, 1), 0.0);
  EXPECT_NE(d_means(0, 2), 0.0);
  EXPECT_NE(d_means(0, 3), 0.0);
}

}  // namespace
}  // namespace ppo_tracking

namespace ppo_tracking {
namespace {

// Through a whole actor network: a sample whose clip binds adds nothing to
// the weight gradient (the same as if its advantage were zero), while one
// inside [1 - c, 1 + c] does.
TEST(PpoLossesTest, ClippedSampleContributesNoActorWeightGradient) {
  const MlpShape shape = MlpShape::tanhHidden(3, {8, 6}, 1, Activation::Relu);
  Mlp<double> actor(shape);
  Random random(4);
  actor.initialise(random);
  actor.bias(2)(0) = 20.0;
  Eigen::MatrixXd states(3, 3);
  for (Eigen::Index i = 0; i < states.size(); ++i) states(i) = random.uniform() - 0.5;
  MlpTape<double> tape(shape, 3);
  const Row means = actor.forward(states, tape);
  const double log_std = std::log(2.0);
  const Row actions = means + row({1.5, -1.0, 0.5});

  const auto weightGradient = [&](double first_ratio, double first_advantage) {
    Row old_log_probabilities(1, 3);
    const double ratios[] = {first_ratio, 1.02, 0.97};
    for (int k = 0; k < 3; ++k)
      old_log_probabilities(0, k) =
          Policy::logProbability(actions(0, k), means(0, k), log_std) - std::log(ratios[k]);
    const Row advantages = row({first_advantage, -0.4, 0.7});
    Row d_means(1, 3);
    double d_log_std;
    clippedSurrogate<double>(means, log_std, actions, old_log_probabilities, advantages,
                             SurrogateSettings{0.1, 0.01}, d_means, d_log_std);
    Eigen::VectorXd gradient(actor.parameters().size());
    actor.backward(tape, d_means, gradient);
    return gradient;
  };
  EXPECT_EQ(weightGradient(1.4, 0.8), weightGradient(1.4, 0.0));   // A > 0, p > 1 + c
  EXPECT_EQ(weightGradient(0.7, -0.8), weightGradient(0.7, 0.0));  // A < 0, p < 1 - c
  EXPECT_NE(weightGradient(1.05, 0.8), weightGradient(1.05, 0.0));
  EXPECT_NE(weightGradient(1.4, -0.8), weightGradient(1.4, 0.0));  // unclipped side
}

}  // namespace
}  // namespace ppo_tracking
