// GCC 12 at -O2 with sanitizers reports the deliberately undefined operands
// inside the AVX-512 intrinsics of Eigen's float kernels as uninitialised;
// the state must be set before Eigen's headers are read.
#pragma GCC diagnostic ignored "-Wuninitialized"

#include "ppo_tracking/ppo/matrix_products.hpp"

#include "ppo_tracking/ppo/activation_functions.hpp"
#include "ppo_tracking/ppo/avx512_gemm.hpp"

namespace ppo_tracking {

namespace {

using FloatProducts = MatrixProducts<float>;

// The kernel works in tiles of 32 rows; row-vector products (the output
// layer) and single samples (acting) stay with Eigen's matrix-vector code,
// which needs no scratch memory.
bool useKernel(Eigen::Index rows, Eigen::Index columns) {
  return avx512::available() && rows >= 16 && columns >= 2;
}

// c <- act(c + bias)
template <typename Scalar>
void finishLayer(const Scalar* bias, Activation activation,
                 Eigen::Ref<Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>> c) {
  if (bias)
    c.colwise() += Eigen::Map<const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>>(bias, c.rows());
  activate(activation, c);
}

}  // namespace

template <typename Scalar>
void MatrixProducts<Scalar>::multiply(const ConstRef& a, const ConstRef& b, const Scalar* bias,
                                      Activation activation, Ref c) {
  c.noalias() = a * b;
  finishLayer(bias, activation, c);
}

template <typename Scalar>
void MatrixProducts<Scalar>::multiplyByTransposed(const ConstRef& a, const ConstRef& b, Ref c) {
  c.noalias() = a * b.transpose();
}

template <typename Scalar>
void MatrixProducts<Scalar>::multiplyTransposed(const ConstRef& a, const ConstRef& b, Ref c) {
  c.noalias() = a.transpose() * b;
}

template <>
void FloatProducts::multiply(const ConstRef& a, const ConstRef& b, const float* bias,
                             Activation activation, Ref c) {
  if (!useKernel(a.rows(), b.cols())) {
    c.noalias() = a * b;
    finishLayer(bias, activation, c);
    return;
  }
  avx512::multiply(int(a.rows()), int(b.cols()), int(a.cols()), {a.data(), a.outerStride(), false},
                   {b.data(), b.outerStride(), false}, bias, activation, c.data(), c.outerStride());
}

template <>
void FloatProducts::multiplyByTransposed(const ConstRef& a, const ConstRef& b, Ref c) {
  if (!useKernel(a.rows(), b.rows())) {
    c.noalias() = a * b.transpose();
    return;
  }
  avx512::multiply(int(a.rows()), int(b.rows()), int(a.cols()), {a.data(), a.outerStride(), false},
                   {b.data(), b.outerStride(), true}, nullptr, Activation::Linear, c.data(),
                   c.outerStride());
}

template <>
void FloatProducts::multiplyTransposed(const ConstRef& a, const ConstRef& b, Ref c) {
  if (!useKernel(a.cols(), b.cols())) {
    c.noalias() = a.transpose() * b;
    return;
  }
  avx512::multiply(int(a.cols()), int(b.cols()), int(a.rows()), {a.data(), a.outerStride(), true},
                   {b.data(), b.outerStride(), false}, nullptr, Activation::Linear, c.data(),
                   c.outerStride());
}

template struct MatrixProducts<float>;
template struct MatrixProducts<double>;

}  // namespace ppo_tracking
