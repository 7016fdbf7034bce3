#include "ppo_tracking/export/rounding_bound.hpp"

#include <algorithm>
#include <cmath>

namespace ppo_tracking {

double roundingBound(const Mlp<float>& network, const float* input) {
  const MlpShape& shape = network.shape();
  constexpr double u = 0x1p-24;
  const double tanh_relative = 2.0 * kTanhUlps * u / (1.0 - 2.0 * kTanhUlps * u);
  Eigen::VectorXd magnitude = Eigen::Map<const Eigen::VectorXf>(input, shape.inputs())
                                  .cast<double>()
                                  .cwiseAbs();                         // A_(l-1)
  Eigen::VectorXd difference = Eigen::VectorXd::Zero(shape.inputs());  // d_(l-1)
  for (int l = 0; l < shape.layers(); ++l) {
    const double m = shape.layerInputs(l) + 1.0;
    const double gamma = m * u / (1.0 - m * u);
    const Eigen::MatrixXd weight = network.weight(l).cast<double>().cwiseAbs();
    const Eigen::VectorXd bias = network.bias(l).cast<double>().cwiseAbs();
    Eigen::VectorXd next =
        (1.0 + gamma) * (weight * difference) + 2.0 * gamma * (weight * magnitude + bias);
    if (shape.activations[l] == Activation::Tanh) {
      // |a_P - a_Q| <= |z_P - z_Q| + t (|a_P| + |a_Q|), |a| <= 1.
      next = next.array() + 2.0 * tanh_relative;
      magnitude = Eigen::VectorXd::Ones(next.size());
    } else {
      // relu, -relu, linear: |a| <= |z| <= the pre-activation's magnitude.
      magnitude = (1.0 + gamma) * (weight * magnitude + bias);
    }
    difference = next;
  }
  return difference.maxCoeff();
}

}  // namespace ppo_tracking
