#pragma once
// The register tiles under linalg/fixed_gemm.hpp: one tile computes up to kColBlock columns of a
// product with its accumulators in registers. Sizes and leading dimensions are template
// parameters, so every loop is unrolled or vectorised completely.
#include <cstring>

namespace ocpgen::linalg {

inline constexpr int kRowBlock = 8;  // doubles per 512-bit register
inline constexpr int padded(int n) { return (n + kRowBlock - 1) / kRowBlock * kRowBlock; }

namespace detail {

// c[0:rows, 0:cols] = (c0[0:rows, 0:cols] if add) + a[0:rows, 0:depth] * b[0:depth, 0:cols],
// cols <= kColBlock, rows a multiple of kRowBlock; b(l, j) is stored at b[l + ldb j], or at
// b[j + ldb l] when b_transposed (b given by its transpose). c0 (leading dimension ldc0) may be c
// itself: it is read before c is written.
#if defined(__AVX512F__)
// With 32 vector registers the accumulators are held as whole registers (GCC / Clang vector
// extension): with plain arrays GCC zeroes a stack copy of them and splits 24 rows into 16 + 8.
// Loads and stores go through memcpy (operands are not aligned); packs are passed by reference
// only (by value they would change the ABI between targets).
using Pack = double __attribute__((vector_size(kRowBlock * sizeof(double))));
// Columns per tile. With 8 columns a tile loads each register of `a` once per 8 FMAs (4: once per
// 4, and the loads and broadcasts bounded the 4-column tiles at ~4.2 of the ~6.4 FMA/ns this core
// sustains), and the tiles of a lower triangle start exactly at their diagonal register block.
// Measured on the aircraft sizes: P [B A] ~380 -> ~285 ns, H ~530 -> ~390 ns; 6 columns (24
// accumulators at 32 rows) was no faster than 8 (32 accumulators, a few spilled).
inline constexpr int kColBlock = 8;
inline void load(Pack& v, const double* p) noexcept { std::memcpy(&v, p, sizeof v); }
inline void store(double* p, const Pack& v) noexcept { std::memcpy(p, &v, sizeof v); }

template <int rows, int depth, int cols, int lda, int ldb, int ldc, bool b_transposed, bool add,
          int ldc0 = ldc>
inline void tile(const double* __restrict a, const double* __restrict b, const double* c0,
                 double* c) noexcept {
  static_assert(rows % kRowBlock == 0, "rows must be padded to whole registers");
  constexpr int R = rows / kRowBlock;
  Pack acc[cols][R];
  for (int j = 0; j < cols; ++j)
    for (int r = 0; r < R; ++r) {
      acc[j][r] = Pack{};
      if (add) load(acc[j][r], c0 + kRowBlock * r + ldc0 * j);
    }
  for (int l = 0; l < depth; ++l) {
    Pack al[R];
    for (int r = 0; r < R; ++r) load(al[r], a + lda * l + kRowBlock * r);
    for (int j = 0; j < cols; ++j) {
      const double blj = b_transposed ? b[j + ldb * l] : b[l + ldb * j];
      for (int r = 0; r < R; ++r) acc[j][r] += al[r] * blj;
    }
  }
  for (int j = 0; j < cols; ++j)
    for (int r = 0; r < R; ++r) store(c + kRowBlock * r + ldc * j, acc[j][r]);
}
#else
// With 16 (or 8) vector registers the accumulators of a tile do not fit anyway; GCC's vectoriser
// does better on plain loops than on register packs (AVX2: 1.45x slower with packs of 4).
inline constexpr int kColBlock = 4;
template <int rows, int depth, int cols, int lda, int ldb, int ldc, bool b_transposed, bool add,
          int ldc0 = ldc>
inline void tile(const double* __restrict a, const double* __restrict b, const double* c0,
                 double* c) noexcept {
  double acc[cols][rows];
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) acc[j][i] = add ? c0[i + ldc0 * j] : 0.0;
  for (int l = 0; l < depth; ++l) {
    const double* al = a + lda * l;
    double bl[cols];
    for (int j = 0; j < cols; ++j) bl[j] = b_transposed ? b[j + ldb * l] : b[l + ldb * j];
    for (int i = 0; i < rows; ++i) {
      const double ai = al[i];
      for (int j = 0; j < cols; ++j) acc[j][i] += ai * bl[j];
    }
  }
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) c[i + ldc * j] = acc[j][i];
}
#endif

}  // namespace detail
}  // namespace ocpgen::linalg
