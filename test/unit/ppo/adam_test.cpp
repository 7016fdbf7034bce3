#include "ppo_tracking/ppo/adam.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ppo_tracking {
namespace {

TEST(AdamTest, TwoStepsMatchTheHandComputedPytorchUpdate) {
  const double lr = 0.1, b1 = 0.9, b2 = 0.999, eps = 1e-8;
  Adam<double> adam(2, AdamSettings{lr, b1, b2, eps});
  Eigen::Vector2d theta(1.0, -2.0);
  const Eigen::Vector2d g1(0.5, -0.1), g2(0.2, 0.3);
  adam.step(theta.data(), g1.data());
  adam.step(theta.data(), g2.data());

  for (int i = 0; i < 2; ++i) {
    double p = i == 0 ? 1.0 : -2.0, m = 0, v = 0;
    const double grads[2] = {g1[i], g2[i]};
    for (int t = 1; t <= 2; ++t) {
      m = b1 * m + (1 - b1) * grads[t - 1];
      v = b2 * v + (1 - b2) * grads[t - 1] * grads[t - 1];
      const double m_hat = m / (1 - std::pow(b1, t));
      const double v_hat = v / (1 - std::pow(b2, t));
      p -= lr * m_hat / (std::sqrt(v_hat) + eps);
    }
    EXPECT_NEAR(theta[i], p, 1e-12) << i;
  }
  EXPECT_EQ(adam.steps(), 2);
}

TEST(AdamTest, SegmentsBehaveLikeOneVector) {
  Adam<float> whole(3, AdamSettings{0.01});
  Adam<float> split(3, AdamSettings{0.01});
  Eigen::Vector3f a(1, 2, 3);
  float head[2] = {1, 2}, tail = 3;
  const Eigen::Vector3f g(0.3f, -0.7f, 0.2f);
  for (int t = 0; t < 3; ++t) {
    whole.step(a.data(), g.data());
    split.step({{head, g.data(), 2}, {&tail, g.data() + 2, 1}});
  }
  EXPECT_EQ(a[0], head[0]);
  EXPECT_EQ(a[1], head[1]);
  EXPECT_EQ(a[2], tail);
  EXPECT_THROW(split.step({{head, g.data(), 2}}), std::invalid_argument);
}

}  // namespace
}  // namespace ppo_tracking
