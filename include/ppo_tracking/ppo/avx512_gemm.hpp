#pragma once

#include <cstddef>

#include "ppo_tracking/ppo/activation.hpp"

namespace ppo_tracking {
namespace avx512 {

// True when this build has the AVX-512 kernel (compiled with -march=native
// on a machine that has AVX-512F).
bool available();

// A column-major matrix operand, optionally used transposed: op(X)(i, j) is
// data[i + j * stride], or data[j + i * stride] when transposed.
struct Operand {
  const float* data;
  std::ptrdiff_t stride;
  bool transposed;
};

// c (rows x columns, column-major with leading dimension ldc) =
//   act(op(a) (rows x depth) * op(b) (depth x columns) + bias),
// bias one value per row, or nullptr. Single-threaded; packing buffers grow
// on first use and are then reused.
void multiply(int rows, int columns, int depth, Operand a, Operand b, const float* bias,
              Activation activation, float* c, std::ptrdiff_t ldc);

}  // namespace avx512
}  // namespace ppo_tracking
