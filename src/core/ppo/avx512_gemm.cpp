#include "ppo_tracking/ppo/avx512_gemm.hpp"

#include <stdexcept>

#ifdef __AVX512F__
// GCC 12 reports the deliberately undefined pass-through operands inside
// the AVX-512 intrinsics (_mm512_undefined_ps) as uninitialised when they
// are inlined here; the state must be set before the headers are read.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

#include <Eigen/Core>
#endif

namespace ppo_tracking {
namespace avx512 {

#ifndef __AVX512F__

bool available() { return false; }

void multiply(int, int, int, Operand, Operand, const float*, Activation, float*, std::ptrdiff_t) {
  throw std::logic_error("avx512::multiply called in a build without AVX-512");
}

#else

namespace {

// Register blocking: a tile of up to kRowsPerTile x kColumnsPerTile of c
// lives in 2 x 12 zmm accumulators; per step of the depth loop the kernel
// loads two vectors of op(a) and broadcasts 12 values of op(b). On Zen 5 this
// runs at about 230 GFLOP/s with everything in L1 (3 x 8 and 4 x 6 tiles: the
// same), about 200 GFLOP/s on the paper's shapes with op(a) streaming from L2.
constexpr int kLanes = 16;
constexpr int kRowsPerTile = 2 * kLanes;
constexpr int kColumnsPerTile = 12;

__mmask16 firstLanes(int count) { return static_cast<__mmask16>((1u << count) - 1u); }

// In place: rows[r] lane k <- rows[k] lane r (a 16 x 16 transpose).
inline __attribute__((always_inline)) void transpose16(__m512 (&rows)[kLanes]) {
  __m512 t[kLanes];
  for (int i = 0; i < kLanes; i += 2) {
    t[i] = _mm512_unpacklo_ps(rows[i], rows[i + 1]);
    t[i + 1] = _mm512_unpackhi_ps(rows[i], rows[i + 1]);
  }
  for (int i = 0; i < kLanes; i += 4) {
    for (int j = 0; j < 2; ++j) {
      rows[i + 2 * j] = _mm512_shuffle_ps(t[i + j], t[i + j + 2], _MM_SHUFFLE(1, 0, 1, 0));
      rows[i + 2 * j + 1] = _mm512_shuffle_ps(t[i + j], t[i + j + 2], _MM_SHUFFLE(3, 2, 3, 2));
    }
  }
  for (int i = 0; i < kLanes; i += 8) {
    for (int j = 0; j < 4; ++j) {
      t[i + j] = _mm512_shuffle_f32x4(rows[i + j], rows[i + j + 4], _MM_SHUFFLE(2, 0, 2, 0));
      t[i + j + 4] = _mm512_shuffle_f32x4(rows[i + j], rows[i + j + 4], _MM_SHUFFLE(3, 1, 3, 1));
    }
  }
  for (int j = 0; j < 8; ++j) {
    rows[j] = _mm512_shuffle_f32x4(t[j], t[j + 8], _MM_SHUFFLE(2, 0, 2, 0));
    rows[j + 8] = _mm512_shuffle_f32x4(t[j], t[j + 8], _MM_SHUFFLE(3, 1, 3, 1));
  }
}

// A transposed op(a) packed per tile row panel: [panel][depth][kRowsPerTile],
// zero padded, 16 x 16 blocks at a time. (A plain op(a) is read in place:
// its columns are contiguous.)
void packTransposedA(int rows, int depth, Operand a, float* packed) {
  __m512 block[kLanes];
  for (int i0 = 0; i0 < rows; i0 += kRowsPerTile) {
    for (int k0 = 0; k0 < depth; k0 += kLanes) {
      const int length = std::min(kLanes, depth - k0);
      const __mmask16 mask = firstLanes(length);
      for (int r0 = 0; r0 < kRowsPerTile; r0 += kLanes) {
        for (int r = 0; r < kLanes; ++r) {
          const int row = i0 + r0 + r;
          block[r] = row < rows ? _mm512_maskz_loadu_ps(mask, a.data + k0 + row * a.stride)
                                : _mm512_setzero_ps();
        }
        transpose16(block);
        for (int k = 0; k < length; ++k)
          _mm512_storeu_ps(packed + (k0 + k) * kRowsPerTile + r0, block[k]);
      }
    }
    packed += std::ptrdiff_t(kRowsPerTile) * depth;
  }
}

// The columns of c split into as few tile panels as possible, of widths that
// differ by at most one (100 columns: 1 x 12 + 8 x 11, not 8 x 12 + 1 x 4),
// so no panel runs a narrow, inefficient tile.
struct ColumnPanels {
  explicit ColumnPanels(int columns)
      : count((columns + kColumnsPerTile - 1) / kColumnsPerTile),
        narrow_width(columns / count),
        wide_panels(columns % count) {}
  int width(int panel) const { return narrow_width + (panel < wide_panels ? 1 : 0); }
  int start(int panel) const { return panel * narrow_width + std::min(panel, wide_panels); }

  int count;
  int narrow_width;
  int wide_panels;
};

// op(b) packed per panel: [panel][depth][kColumnsPerTile], zero padded. Rows
// are written as whole vectors in increasing order, each spilling into the
// next (which then overwrites it): the buffer needs kLanes floats of slack.
void packB(const ColumnPanels& panels, int depth, Operand b, float* packed) {
  __m512 block[kLanes];
  for (int panel = 0; panel < panels.count; ++panel) {
    const int j0 = panels.start(panel);
    const int width = panels.width(panel);
    if (b.transposed) {  // rows of op(b) are contiguous
      for (int k = 0; k < depth; ++k)
        _mm512_storeu_ps(packed + k * kColumnsPerTile,
                         _mm512_maskz_loadu_ps(firstLanes(width), b.data + j0 + k * b.stride));
    } else {  // columns of op(b) are contiguous: transpose 16 x 16 blocks
      for (int k0 = 0; k0 < depth; k0 += kLanes) {
        const int length = std::min(kLanes, depth - k0);
        for (int j = 0; j < kLanes; ++j) {
          block[j] = j < width ? _mm512_maskz_loadu_ps(firstLanes(length),
                                                       b.data + k0 + (j0 + j) * b.stride)
                               : _mm512_setzero_ps();
        }
        transpose16(block);
        for (int k = 0; k < length; ++k)
          _mm512_storeu_ps(packed + (k0 + k) * kColumnsPerTile, block[k]);
      }
    }
    packed += std::ptrdiff_t(kColumnsPerTile) * depth;
  }
}

// The layer's activation on accumulators, before they are stored; tanh is
// Eigen's, as Eigen's array tanh() computes it.
inline __attribute__((always_inline)) __m512 activate(Activation activation, __m512 z) {
  switch (activation) {
    case Activation::Tanh:
      return Eigen::internal::ptanh(z);
    case Activation::Relu:
      return _mm512_max_ps(z, _mm512_setzero_ps());
    case Activation::NegativeRelu:
      return _mm512_min_ps(_mm512_sub_ps(_mm512_setzero_ps(), z), _mm512_setzero_ps());
    case Activation::Linear:
      break;
  }
  return z;
}

struct Tile {
  int depth;
  const float* a;         // op(a)(i0, 0)
  std::ptrdiff_t a_step;  // floats from op(a)(i, k) to op(a)(i, k + 1)
  __mmask16 last_rows;    // valid lanes of the last vector
  const float* b;         // packed panel
  const float* bias;      // bias[i0], or nullptr
  Activation activation;
  float* c;  // c(i0, j0)
  std::ptrdiff_t ldc;
};

// The unroll pragmas are what lets GCC keep acc[][] in registers: left as
// loops, the array lives on the stack and every FMA stores to it.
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
      _Pragma("GCC unroll 4") for (int v = 0; v < kVectors; ++v) acc[v][j] =
          _mm512_fmadd_ps(av[v], bj, acc[v][j]);
    }
  }
  _Pragma("GCC unroll 16") for (int j = 0; j < kColumns; ++j) {
    _Pragma("GCC unroll 4") for (int v = 0; v < kVectors; ++v) acc[v][j] =
        activate(t.activation, acc[v][j]);
  }
  _Pragma("GCC unroll 16") for (int j = 0; j < kColumns; ++j) {
    float* c = t.c + j * t.ldc;
    _Pragma("GCC unroll 4") for (int v = 0; v < kVectors - 1; ++v)
        _mm512_storeu_ps(c + v * kLanes, acc[v][j]);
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
const std::array<TileFunction, kColumnsPerTile> kTiles[] = {
    tileTable<1>(std::make_integer_sequence<int, kColumnsPerTile>()),
    tileTable<2>(std::make_integer_sequence<int, kColumnsPerTile>()),
};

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
              Activation activation, float* c, std::ptrdiff_t ldc) {
  const ColumnPanels panels(columns);
  std::vector<float>& packed_b = packedBBuffer();
  const std::size_t packed_b_size = std::size_t(panels.count) * kColumnsPerTile * depth + kLanes;
  if (packed_b.size() < packed_b_size) packed_b.resize(packed_b_size);
  packB(panels, depth, b, packed_b.data());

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

  for (int panel = 0; panel < panels.count; ++panel) {
    const int j0 = panels.start(panel);
    const float* b_panel = packed_b.data() + std::ptrdiff_t(panel) * kColumnsPerTile * depth;
    for (int i0 = 0, row_panel = 0; i0 < rows; i0 += kRowsPerTile, ++row_panel) {
      const int height = std::min(kRowsPerTile, rows - i0);
      const int vectors = (height + kLanes - 1) / kLanes;
      const Tile tile{depth,      a_data + row_panel * a_panel_step,
                      a_step,     firstLanes(height - (vectors - 1) * kLanes),
                      b_panel,    bias ? bias + i0 : nullptr,
                      activation, c + i0 + j0 * ldc,
                      ldc};
      kTiles[vectors - 1][panels.width(panel) - 1](tile);
    }
  }
}

#pragma GCC diagnostic pop

#endif

}  // namespace avx512
}  // namespace ppo_tracking
