#include "ppo_tracking/ppo/avx512_gemm.hpp"

#include <stdexcept>

#ifdef __AVX512F__
#include <immintrin.h>

#include <array>
#include <vector>
#endif

namespace ppo_tracking {
namespace avx512 {

#ifndef __AVX512F__

bool available() { return false; }

void multiply(int, int, int, Operand, Operand, const float*, float*, std::ptrdiff_t) {
  throw std::logic_error("avx512::multiply called in a build without AVX-512");
}

#else

namespace {

// Register blocking: a tile of kRowsPerTile x kColumnsPerTile of c lives in
// 2 x kColumnsPerTile zmm accumulators; per step of the depth loop the kernel
// loads two vectors of op(a) and broadcasts kColumnsPerTile values of op(b).
constexpr int kLanes = 16;
constexpr int kRowsPerTile = 2 * kLanes;
constexpr int kColumnsPerTile = 12;

// op(b) packed per tile column panel: [panel][depth][kColumnsPerTile], zero padded.
void packB(int columns, int depth, Operand b, float* packed) {
  for (int j0 = 0; j0 < columns; j0 += kColumnsPerTile) {
    const int width = std::min(kColumnsPerTile, columns - j0);
    for (int k = 0; k < depth; ++k, packed += kColumnsPerTile) {
      int j = 0;
      if (b.transposed) {
        for (; j < width; ++j) packed[j] = b.data[(j0 + j) + k * b.stride];
      } else {
        for (; j < width; ++j) packed[j] = b.data[k + (j0 + j) * b.stride];
      }
      for (; j < kColumnsPerTile; ++j) packed[j] = 0.0f;
    }
  }
}

// A transposed op(a) packed per tile row panel: [panel][depth][kRowsPerTile],
// zero padded. (A plain op(a) is read in place: its columns are contiguous.)
void packTransposedA(int rows, int depth, Operand a, float* packed) {
  for (int i0 = 0; i0 < rows; i0 += kRowsPerTile) {
    const int height = std::min(kRowsPerTile, rows - i0);
    for (int k = 0; k < depth; ++k, packed += kRowsPerTile) {
      int i = 0;
      for (; i < height; ++i) packed[i] = a.data[k + (i0 + i) * a.stride];
      for (; i < kRowsPerTile; ++i) packed[i] = 0.0f;
    }
  }
}

struct Tile {
  int depth;
  const float* a;         // op(a)(i0, 0)
  std::ptrdiff_t a_step;  // floats from op(a)(i, k) to op(a)(i, k + 1)
  __mmask16 last_rows;    // valid lanes of the last vector
  const float* b;         // packed panel
  const float* bias;      // bias[i0], or nullptr
  float* c;               // c(i0, j0)
  std::ptrdiff_t ldc;
};

template <int kVectors, int kColumns>
void multiplyTile(const Tile& t) {
  __m512 acc[kVectors][kColumns];
  _Pragma("GCC unroll 4") for (int v = 0; v < kVectors; ++v) {
    const __mmask16 mask = v == kVectors - 1 ? t.last_rows : __mmask16(0xFFFF);
    const __m512 init =
        t.bias ? _mm512_maskz_loadu_ps(mask, t.bias + v * kLanes) : _mm512_setzero_ps();
    _Pragma("GCC unroll 16") for (int j = 0; j < kColumns; ++j) acc[v][j] = init;
  }
  const float* a = t.a;
  const float* b = t.b;
  for (int k = 0; k < t.depth; ++k, a += t.a_step, b += kColumnsPerTile) {
    __m512 av[kVectors];
    _Pragma("GCC unroll 4") for (int v = 0; v < kVectors; ++v) {
      av[v] = v == kVectors - 1 ? _mm512_maskz_loadu_ps(t.last_rows, a + v * kLanes)
                                : _mm512_loadu_ps(a + v * kLanes);
    }
    _Pragma("GCC unroll 16") for (int j = 0; j < kColumns; ++j) {
      const __m512 bj = _mm512_set1_ps(b[j]);
      _Pragma("GCC unroll 4") for (int v = 0; v < kVectors; ++v) acc[v][j] = _mm512_fmadd_ps(av[v], bj, acc[v][j]);
    }
  }
  _Pragma("GCC unroll 16") for (int j = 0; j < kColumns; ++j) {
    float* c = t.c + j * t.ldc;
    _Pragma("GCC unroll 4") for (int v = 0; v < kVectors - 1; ++v) _mm512_storeu_ps(c + v * kLanes, acc[v][j]);
    _mm512_mask_storeu_ps(c + (kVectors - 1) * kLanes, t.last_rows, acc[kVectors - 1][j]);
  }
}

using TileFunction = void (*)(const Tile&);

template <int kVectors, int... kColumns>
constexpr std::array<TileFunction, sizeof...(kColumns)> tileTable(
    std::integer_sequence<int, kColumns...>) {
  return {&multiplyTile<kVectors, kColumns + 1>...};
}

// kTiles[vectors - 1][columns - 1]
const std::array<TileFunction, kColumnsPerTile> kTiles[2] = {
    tileTable<1>(std::make_integer_sequence<int, kColumnsPerTile>()),
    tileTable<2>(std::make_integer_sequence<int, kColumnsPerTile>())};

std::vector<float>& packedABuffer() {
  thread_local std::vector<float> buffer;
  return buffer;
}

std::vector<float>& packedBBuffer() {
  thread_local std::vector<float> buffer;
  return buffer;
}

std::size_t roundUp(int value, int multiple) {
  return static_cast<std::size_t>((value + multiple - 1) / multiple) * multiple;
}

}  // namespace

bool available() { return true; }

void multiply(int rows, int columns, int depth, Operand a, Operand b, const float* bias,
              float* c, std::ptrdiff_t ldc) {
  std::vector<float>& packed_b = packedBBuffer();
  const std::size_t packed_b_size = roundUp(columns, kColumnsPerTile) * depth;
  if (packed_b.size() < packed_b_size) packed_b.resize(packed_b_size);
  packB(columns, depth, b, packed_b.data());

  const float* a_data = a.data;
  std::ptrdiff_t a_step = a.stride;
  std::ptrdiff_t a_panel_step = kRowsPerTile;
  if (a.transposed) {
    std::vector<float>& packed_a = packedABuffer();
    const std::size_t packed_a_size = roundUp(rows, kRowsPerTile) * depth;
    if (packed_a.size() < packed_a_size) packed_a.resize(packed_a_size);
    packTransposedA(rows, depth, a, packed_a.data());
    a_data = packed_a.data();
    a_step = kRowsPerTile;
    a_panel_step = std::ptrdiff_t(kRowsPerTile) * depth;
  }

  for (int j0 = 0; j0 < columns; j0 += kColumnsPerTile) {
    const int width = std::min(kColumnsPerTile, columns - j0);
    const float* b_panel = packed_b.data() + std::ptrdiff_t(j0) * depth;
    for (int i0 = 0, panel = 0; i0 < rows; i0 += kRowsPerTile, ++panel) {
      const int height = std::min(kRowsPerTile, rows - i0);
      const int vectors = (height + kLanes - 1) / kLanes;
      const int last_lanes = height - (vectors - 1) * kLanes;
      const Tile tile{depth,
                      a_data + panel * a_panel_step,
                      a_step,
                      static_cast<__mmask16>((1u << last_lanes) - 1u),
                      b_panel,
                      bias ? bias + i0 : nullptr,
                      c + i0 + j0 * ldc,
                      ldc};
      kTiles[vectors - 1][width - 1](tile);
    }
  }
}

#endif

}  // namespace avx512
}  // namespace ppo_tracking
