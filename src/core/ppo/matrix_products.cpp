#include "ppo_tracking/ppo/matrix_products.hpp"

#include <algorithm>
#include <atomic>
#include <vector>

#include <libxsmm.h>

#include "ppo_tracking/ppo/activation_functions.hpp"

namespace ppo_tracking {

namespace {

using FloatProducts = MatrixProducts<float>;
using Kernel = libxsmm_smmfunction;

std::atomic<ProductBackend> backend{ProductBackend::Libxsmm};

// Row-vector products (the output layer) and single samples (acting) run
// faster in Eigen's matrix-vector code than in a JIT kernel.
bool useLibxsmm(Eigen::Index rows, Eigen::Index columns) {
  return backend.load(std::memory_order_relaxed) == ProductBackend::Libxsmm && rows >= 16 &&
         columns >= 2;
}

// c = op(a) op(b) with beta = 0, column-major; libxsmm keeps the code of
// every shape it has compiled in its registry, so a repeated dispatch is a
// look-up. nullptr when libxsmm has no kernel for the shape.
Kernel dispatch(Eigen::Index m, Eigen::Index n, Eigen::Index k, Eigen::Index lda, Eigen::Index ldb,
                Eigen::Index ldc, int flags) {
  const libxsmm_blasint sizes[] = {libxsmm_blasint(m),   libxsmm_blasint(n),
                                   libxsmm_blasint(k),   libxsmm_blasint(lda),
                                   libxsmm_blasint(ldb), libxsmm_blasint(ldc)};
  const float alpha = 1, beta = 0;
  const int prefetch = LIBXSMM_PREFETCH_NONE;
  return libxsmm_smmdispatch(sizes[0], sizes[1], sizes[2], &sizes[3], &sizes[4], &sizes[5], &alpha,
                             &beta, &flags, &prefetch);
}

// c <- act(c + bias)
template <typename Scalar>
void finishLayer(const Scalar* bias, Activation activation,
                 Eigen::Ref<Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>> c) {
  if (bias)
    c.colwise() += Eigen::Map<const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>>(bias, c.rows());
  activate(activation, c);
}

// The forward product runs in blocks of this many columns, each finished
// (bias, activation) while it is still in cache.
constexpr Eigen::Index kColumnBlock = 32;

// c = act(a b + bias) through libxsmm; false when it has no kernel.
bool multiplyInBlocks(const FloatProducts::ConstRef& a, const FloatProducts::ConstRef& b,
                      const float* bias, Activation activation, FloatProducts::Ref c) {
  const Eigen::Index n = b.cols(), block = std::min(n, kColumnBlock), rest = n % block;
  const Kernel full = dispatch(a.rows(), block, a.cols(), a.outerStride(), b.outerStride(),
                               c.outerStride(), LIBXSMM_GEMM_FLAG_NONE);
  const Kernel last = rest ? dispatch(a.rows(), rest, a.cols(), a.outerStride(), b.outerStride(),
                                      c.outerStride(), LIBXSMM_GEMM_FLAG_NONE)
                           : full;
  if (!full || !last) return false;
  for (Eigen::Index j = 0; j < n; j += block) {
    const Eigen::Index width = std::min(block, n - j);
    (width == block ? full : last)(a.data(), b.data() + j * b.outerStride(),
                                   c.data() + j * c.outerStride());
    finishLayer<float>(bias, activation, c.middleCols(j, width));
  }
  return true;
}

}  // namespace

void useProductBackend(ProductBackend chosen) { backend.store(chosen); }

ProductBackend productBackend() { return backend.load(); }

std::string productDispatchTarget() {
  if (productBackend() == ProductBackend::Eigen) return "eigen";
  return libxsmm_get_target_arch();
}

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
  if (useLibxsmm(a.rows(), b.cols()) && multiplyInBlocks(a, b, bias, activation, c)) return;
  c.noalias() = a * b;
  finishLayer(bias, activation, c);
}

template <>
void FloatProducts::multiplyByTransposed(const ConstRef& a, const ConstRef& b, Ref c) {
  if (useLibxsmm(a.rows(), b.rows())) {
    if (const Kernel kernel =
            dispatch(a.rows(), b.rows(), a.cols(), a.outerStride(), b.outerStride(),
                     c.outerStride(), LIBXSMM_GEMM_FLAG_TRANS_B)) {
      kernel(a.data(), b.data(), c.data());
      return;
    }
  }
  c.noalias() = a * b.transpose();
}

// libxsmm 1.17 compiles no kernel with a transposed first operand: a^T is
// copied (libxsmm's transpose) into per-thread scratch and multiplied as is.
template <>
void FloatProducts::multiplyTransposed(const ConstRef& a, const ConstRef& b, Ref c) {
  if (useLibxsmm(a.cols(), b.cols())) {
    if (const Kernel kernel = dispatch(a.cols(), b.cols(), a.rows(), a.cols(), b.outerStride(),
                                       c.outerStride(), LIBXSMM_GEMM_FLAG_NONE)) {
      thread_local std::vector<float> transposed;  // grows to the largest a, then reused
      transposed.resize(std::max(transposed.size(), std::size_t(a.size())));
      libxsmm_otrans(transposed.data(), a.data(), sizeof(float), libxsmm_blasint(a.rows()),
                     libxsmm_blasint(a.cols()), libxsmm_blasint(a.outerStride()),
                     libxsmm_blasint(a.cols()));
      kernel(transposed.data(), b.data(), c.data());
      return;
    }
  }
  c.noalias() = a.transpose() * b;
}

template struct MatrixProducts<float>;
template struct MatrixProducts<double>;

}  // namespace ppo_tracking
