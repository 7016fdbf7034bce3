#pragma once

#include <string>

#include <Eigen/Core>

#include "ppo_tracking/ppo/activation.hpp"

namespace ppo_tracking {

// Which code computes the float products. libxsmm JIT-compiles a kernel per
// shape for the instruction set it finds at run time (LIBXSMM_TARGET
// overrides it); Eigen is what the build's flags give (SSE2 by default).
enum class ProductBackend { Libxsmm, Eigen };

// For the whole process (benches and tests compare the two); Libxsmm unless set.
void useProductBackend(ProductBackend backend);
ProductBackend productBackend();

// The code path the float products of this process take: libxsmm's target
// ("hsw", "skx", "cpx", ...) or "eigen". Results are bitwise reproducible
// for one value of this (same build), not across values.
std::string productDispatchTarget();

// The three dense products of a network's forward and backward pass, into
// preallocated column-major destinations of the right size. float runs
// libxsmm kernels for products of at least 16 rows and 2 columns (single
// samples and row vectors stay with Eigen's matrix-vector code); double
// (gradient checks) runs Eigen.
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
