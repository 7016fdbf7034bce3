#pragma once

#include <vector>

#include <Eigen/Core>

#include "ppo_tracking/ppo/mlp_shape.hpp"
#include "ppo_tracking/random.hpp"

namespace ppo_tracking {

template <typename Scalar>
class Mlp;

// What a forward pass records for the backward pass, plus the backward
// scratch: preallocated for up to `max_columns` samples, so neither pass
// allocates. Samples are columns (features x batch).
template <typename Scalar>
class MlpTape {
 public:
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using ConstBlock = Eigen::Block<const Matrix, Eigen::Dynamic, Eigen::Dynamic, true>;

  MlpTape(const MlpShape& shape, int max_columns);

  int maxColumns() const { return max_columns_; }
  int columns() const { return columns_; }
  // The network's outputs of the last forward pass (outputs x columns()).
  ConstBlock output() const { return activations_.back().leftCols(columns_); }

 private:
  friend class Mlp<Scalar>;
  using InputMap = Eigen::Map<const Matrix, 0, Eigen::OuterStride<>>;

  int max_columns_;
  int columns_ = 0;
  InputMap input_{nullptr, 0, 0, Eigen::OuterStride<>(1)};
  std::vector<Matrix> activations_;  // layer outputs after the activation
  std::vector<Matrix> deltas_;       // d loss / d pre-activation, per layer
};

// Fully connected network on a flat, contiguous parameter buffer (so an
// optimiser, a soft update, a copy or a file sees one vector). Layer l maps
// sizes[l] inputs to sizes[l+1] outputs: a_l = act_l(W_l a_{l-1} + b_l).
template <typename Scalar>
class Mlp {
 public:
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using ConstMatrixRef = Eigen::Ref<const Matrix>;

  // Parameters start at zero; call initialise().
  explicit Mlp(MlpShape shape);

  // PyTorch's nn.Linear default: weights and biases U(-1/sqrt(fan_in), 1/sqrt(fan_in)).
  void initialise(Random& random);

  const MlpShape& shape() const { return shape_; }
  Vector& parameters() { return parameters_; }
  const Vector& parameters() const { return parameters_; }

  Eigen::Map<Matrix> weight(int layer);
  Eigen::Map<const Matrix> weight(int layer) const;
  Eigen::Map<Vector> bias(int layer);
  Eigen::Map<const Vector> bias(int layer) const;

  // Evaluates the network on the columns of `input` (inputs x n, n <=
  // tape.maxColumns()) and records them in `tape`. `input` must be a matrix,
  // map or block that outlives the matching backward() (an expression would
  // be evaluated into a temporary that dies here). Returns tape.output().
  typename MlpTape<Scalar>::ConstBlock forward(const ConstMatrixRef& input,
                                               MlpTape<Scalar>& tape) const;

  // Back-propagates d loss / d output (outputs x n) through the pass recorded
  // in `tape`: writes d loss / d parameters to `gradient` (laid out like
  // parameters()) and, only if asked, d loss / d input to `input_gradient`.
  void backward(MlpTape<Scalar>& tape, const ConstMatrixRef& output_gradient,
                Eigen::Ref<Vector> gradient, Matrix* input_gradient = nullptr) const;

 private:
  MlpShape shape_;
  Vector parameters_;
};

extern template class MlpTape<float>;
extern template class MlpTape<double>;
extern template class Mlp<float>;
extern template class Mlp<double>;

}  // namespace ppo_tracking
