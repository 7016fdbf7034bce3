#pragma once

#include <Eigen/Core>

#include "ppo_tracking/ppo/activation.hpp"

namespace ppo_tracking {

// The three dense products of a network's forward and backward pass, into
// preallocated column-major destinations of the right size (no allocation).
// float runs a hand-written AVX-512 kernel when the build has AVX-512
// (see matrix_products.cpp), double (gradient checks) runs Eigen.
template <typename Scalar>
struct MatrixProducts {
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using ConstRef = Eigen::Ref<const Matrix>;
  using Ref = Eigen::Ref<Matrix>;

  // c = act(a b + bias): a layer's forward pass (bias broadcast over columns)
  static void multiply(const ConstRef& a, const ConstRef& b, const Scalar* bias,
                       Activation activation, Ref c);
  // c = a b^T
  static void multiplyByTransposed(const ConstRef& a, const ConstRef& b, Ref c);
  // c = a^T b
  static void multiplyTransposed(const ConstRef& a, const ConstRef& b, Ref c);
};

template <>
void MatrixProducts<float>::multiply(const ConstRef& a, const ConstRef& b, const float* bias,
                                     Activation activation, Ref c);
template <>
void MatrixProducts<float>::multiplyByTransposed(const ConstRef& a, const ConstRef& b, Ref c);
template <>
void MatrixProducts<float>::multiplyTransposed(const ConstRef& a, const ConstRef& b, Ref c);

extern template struct MatrixProducts<float>;
extern template struct MatrixProducts<double>;

}  // namespace ppo_tracking
