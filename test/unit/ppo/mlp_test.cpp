#include "ppo_tracking/ppo/mlp.hpp"

#include <gtest/gtest.h>

#include "finite_difference.hpp"

namespace ppo_tracking {
namespace {

Eigen::MatrixXd randomMatrix(Random& random, int rows, int columns) {
  Eigen::MatrixXd m(rows, columns);
  for (Eigen::Index i = 0; i < m.size(); ++i) m(i) = 2 * random.uniform() - 1;
  return m;
}

// loss = sum(weights .* network(input)): its gradient is backward(weights).
void expectGradientsMatchFiniteDifferences(const MlpShape& shape) {
  Random random(7);
  Mlp<double> network(shape);
  network.initialise(random);
  network.parameters() *= 3.0;  // push hidden units into the curved part of tanh
  const int batch = 5;
  const Eigen::MatrixXd input = randomMatrix(random, shape.inputs(), batch);
  const Eigen::MatrixXd weights = randomMatrix(random, shape.outputs(), batch);
  MlpTape<double> tape(shape, batch);

  network.forward(input, tape);
  Eigen::VectorXd gradient(network.parameters().size());
  Eigen::MatrixXd input_gradient;
  network.backward(tape, weights, gradient, &input_gradient);

  const auto lossOfParameters = [&](const Eigen::VectorXd& parameters) {
    Mlp<double> probe(shape);
    probe.parameters() = parameters;
    MlpTape<double> probe_tape(shape, batch);
    return weights.cwiseProduct(probe.forward(input, probe_tape)).sum();
  };
  const auto lossOfInput = [&](const Eigen::VectorXd& flat_input) {
    MlpTape<double> probe_tape(shape, batch);
    const Eigen::MatrixXd x =
        Eigen::Map<const Eigen::MatrixXd>(flat_input.data(), shape.inputs(), batch);
    return weights.cwiseProduct(network.forward(x, probe_tape)).sum();
  };
  EXPECT_LT(relativeError(gradient, centralDifferences(lossOfParameters, network.parameters())),
            1e-6);
  const Eigen::VectorXd flat_input = Eigen::Map<const Eigen::VectorXd>(input.data(), input.size());
  const Eigen::VectorXd flat_input_gradient =
      Eigen::Map<const Eigen::VectorXd>(input_gradient.data(), input_gradient.size());
  EXPECT_LT(relativeError(flat_input_gradient, centralDifferences(lossOfInput, flat_input)), 1e-6);
}

TEST(MlpTest, TanhHiddenLayersWithLinearHeadMatchFiniteDifferences) {
  expectGradientsMatchFiniteDifferences(MlpShape::tanhHidden(3, {6, 4}, 2, Activation::Linear));
}

TEST(MlpTest, ReluHeadMatchesFiniteDifferences) {
  MlpShape shape = MlpShape::tanhHidden(4, {7, 5}, 3, Activation::Relu);
  expectGradientsMatchFiniteDifferences(shape);
}

TEST(MlpTest, NegativeReluHeadMatchesFiniteDifferences) {
  expectGradientsMatchFiniteDifferences(
      MlpShape::tanhHidden(5, {6, 3}, 3, Activation::NegativeRelu));
}

TEST(MlpTest, ReluAndNegativeReluHiddenLayersMatchFiniteDifferences) {
  MlpShape shape{{3, 8, 6, 2}, {Activation::Relu, Activation::NegativeRelu, Activation::Linear}};
  expectGradientsMatchFiniteDifferences(shape);
}

TEST(MlpTest, KernelSizedFloatNetworkMatchesDouble) {
  // The float products take the AVX-512 kernel from 16 rows up; compare a
  // float network against the same network in double.
  const MlpShape shape = MlpShape::tanhHidden(3, {37, 45}, 1, Activation::Relu);
  Random random(3);
  Mlp<double> exact(shape);
  exact.initialise(random);
  Mlp<float> fast(shape);
  fast.parameters() = exact.parameters().cast<float>();
  const int batch = 29;
  const Eigen::MatrixXd input = randomMatrix(random, 3, batch);
  const Eigen::MatrixXd weights = randomMatrix(random, 1, batch);
  MlpTape<double> exact_tape(shape, batch);
  MlpTape<float> fast_tape(shape, batch);
  const Eigen::MatrixXd exact_output = exact.forward(input, exact_tape);
  const Eigen::MatrixXf input_float = input.cast<float>();
  const Eigen::MatrixXf fast_output = fast.forward(input_float, fast_tape);
  EXPECT_LT((fast_output.cast<double>() - exact_output).norm(), 1e-5 * exact_output.norm());
  Eigen::VectorXd exact_gradient(exact.parameters().size());
  Eigen::VectorXf fast_gradient(fast.parameters().size());
  exact.backward(exact_tape, weights, exact_gradient);
  fast.backward(fast_tape, weights.cast<float>(), fast_gradient);
  EXPECT_LT(relativeError(fast_gradient.cast<double>(), exact_gradient), 1e-5);
}

TEST(MlpTest, InitialisationFollowsPytorchLinearBounds) {
  const MlpShape shape = MlpShape::tanhHidden(4, {400, 300}, 1, Activation::Relu);
  Mlp<float> network(shape);
  Random random(11);
  network.initialise(random);
  for (int l = 0; l < shape.layers(); ++l) {
    const float bound = 1.0f / std::sqrt(static_cast<float>(shape.layerInputs(l)));
    EXPECT_LE(network.weight(l).cwiseAbs().maxCoeff(), bound);
    EXPECT_LE(network.bias(l).cwiseAbs().maxCoeff(), bound);
    EXPECT_GT(network.weight(l).cwiseAbs().maxCoeff(), 0.9f * bound);
    EXPECT_NEAR(network.weight(l).mean(), 0.0f, 0.1f * bound);
  }
}

TEST(MlpTest, ParametersAreOneFlatBufferWithLayerViews) {
  const MlpShape shape = MlpShape::tanhHidden(2, {3}, 1, Activation::Linear);
  Mlp<double> network(shape);
  EXPECT_EQ(network.parameters().size(), 2 * 3 + 3 + 3 * 1 + 1);
  network.weight(1)(0, 2) = 5.0;
  network.bias(1)(0) = 7.0;
  EXPECT_EQ(network.parameters()[2 * 3 + 3 + 2], 5.0);
  EXPECT_EQ(network.parameters()[2 * 3 + 3 + 3], 7.0);
}

TEST(MlpTest, NegativeReluHeadIsNeverPositive) {
  const MlpShape shape = MlpShape::tanhHidden(2, {8}, 1, Activation::NegativeRelu);
  Mlp<double> network(shape);
  Random random(5);
  network.initialise(random);
  MlpTape<double> tape(shape, 50);
  EXPECT_LE(network.forward(randomMatrix(random, 2, 50) * 10, tape).maxCoeff(), 0.0);
}

}  // namespace
}  // namespace ppo_tracking
