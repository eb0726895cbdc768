#pragma once
// The register tiles under linalg/fixed_gemm.hpp: one tile computes up to kColBlock columns of a
// product with its accumulators in registers. Sizes and leading dimensions are template
// parameters, so every loop is unrolled or vectorised completely.
#include <cstring>
#include <utility>

namespace ocpgen::linalg {

// Doubles per vector register of the build's instruction set (chosen at build time). Operands are
// padded to whole registers; without SIMD (1) nothing is padded, so scalar code does no padding work.
#if defined(__AVX512F__)
inline constexpr int kRowBlock = 8;
#elif defined(__AVX__)
inline constexpr int kRowBlock = 4;
#elif defined(__SSE2__) || defined(__ARM_NEON)
inline constexpr int kRowBlock = 2;
#else
inline constexpr int kRowBlock = 1;
#endif
inline constexpr int padded(int n) { return (n + kRowBlock - 1) / kRowBlock * kRowBlock; }

namespace detail {

// c[0:rows, 0:cols] = (c0[0:rows, 0:cols] if add) + a[0:rows, 0:depth] * b[0:depth, 0:cols],
// cols <= kColBlock, rows a multiple of kRowBlock; b(l, j) is stored at b[l + ldb j], or at
// b[j + ldb l] when b_transposed (b given by its transpose). c0 (leading dimension ldc0) may be c
// itself: it is read before c is written.
#if defined(__AVX512F__) || defined(__AVX__) || defined(__SSE2__) || defined(__ARM_NEON)
// The accumulators are held as whole registers (GCC / Clang vector extension): with plain arrays
// GCC zeroes a stack copy of them and splits 24 rows into 16 + 8. Loads and stores go through
// memcpy (operands are not aligned); packs are passed by reference only (by value they would
// change the ABI between targets).
// A float build keeps the double's row block (kRowBlock floats, half a register): the padding of
// the operands is then the same in both precisions.
template <class Scalar>
struct PackType;
template <>
struct PackType<double> {
  typedef double type __attribute__((vector_size(kRowBlock * sizeof(double))));
};
template <>
struct PackType<float> {
  typedef float type __attribute__((vector_size(kRowBlock * sizeof(float))));
};
template <class Scalar>
using PackOf = typename PackType<Scalar>::type;
using Pack = PackOf<double>;
template <class P, class Scalar>
inline void load(P& v, const Scalar* p) noexcept { std::memcpy(&v, p, sizeof v); }
template <class P, class Scalar>
inline void store(Scalar* p, const P& v) noexcept { std::memcpy(p, &v, sizeof v); }
#if defined(__AVX512F__)
// 32 registers: the whole tile height at once, 8 columns, so each register of `a` is loaded once
// per 8 FMAs and the tiles of a lower triangle start exactly at their diagonal register block.
inline constexpr int kColBlock = 8;
inline constexpr int kPacksPerBlock = 1 << 20;
#else
// 16 registers: blocks of 3 packs x 4 columns, 12 accumulators beside the 3 packs of `a` and one
// broadcast of b (a whole tile height of accumulators would be spilled to the stack).
inline constexpr int kColBlock = 4;
inline constexpr int kPacksPerBlock = 3;
#endif

// One register block: R packs of rows, all in registers through the depth loop.
template <int R, int depth, int cols, int lda, int ldb, int ldc, bool b_transposed, bool add,
          int ldc0, class Scalar>
inline void block(const Scalar* __restrict a, const Scalar* __restrict b, const Scalar* c0,
                  Scalar* c) noexcept {
  using Pack = PackOf<Scalar>;
  Pack acc[cols][R];
#pragma GCC unroll 8
  for (int j = 0; j < cols; ++j)
#pragma GCC unroll 8
    for (int r = 0; r < R; ++r) {
      acc[j][r] = Pack{};
      if (add) load(acc[j][r], c0 + kRowBlock * r + ldc0 * j);
    }
  for (int l = 0; l < depth; ++l) {
    Pack al[R];
#pragma GCC unroll 8
    for (int r = 0; r < R; ++r) load(al[r], a + lda * l + kRowBlock * r);
#pragma GCC unroll 8
    for (int j = 0; j < cols; ++j) {
      const Scalar blj = b_transposed ? b[j + ldb * l] : b[l + ldb * j];
#pragma GCC unroll 8
      for (int r = 0; r < R; ++r) acc[j][r] += al[r] * blj;
    }
  }
#pragma GCC unroll 8
  for (int j = 0; j < cols; ++j)
#pragma GCC unroll 8
    for (int r = 0; r < R; ++r) store(c + kRowBlock * r + ldc * j, acc[j][r]);
}

template <int rows, int depth, int cols, int lda, int ldb, int ldc, bool b_transposed, bool add,
          int ldc0 = ldc, class Scalar>
inline void tile(const Scalar* __restrict a, const Scalar* __restrict b, const Scalar* c0,
                 Scalar* c) noexcept {
  static_assert(rows % kRowBlock == 0, "rows must be padded to whole registers");
  constexpr int P = rows / kRowBlock, B = kPacksPerBlock;
  [&]<int... I>(std::integer_sequence<int, I...>) {
    (block<(P - B * I < B ? P - B * I : B), depth, cols, lda, ldb, ldc, b_transposed, add, ldc0>(
         a + kRowBlock * B * I, b, c0 + kRowBlock * B * I, c + kRowBlock * B * I),
     ...);
  }(std::make_integer_sequence<int, (P + B - 1) / B>{});
}
#else
// Without SIMD: plain loops over unpadded rows.
inline constexpr int kColBlock = 4;
template <int rows, int depth, int cols, int lda, int ldb, int ldc, bool b_transposed, bool add,
          int ldc0 = ldc, class Scalar>
inline void tile(const Scalar* __restrict a, const Scalar* __restrict b, const Scalar* c0,
                 Scalar* c) noexcept {
  Scalar acc[cols][rows];
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) acc[j][i] = add ? c0[i + ldc0 * j] : Scalar(0);
  for (int l = 0; l < depth; ++l) {
    const Scalar* al = a + lda * l;
    Scalar bl[cols];
    for (int j = 0; j < cols; ++j) bl[j] = b_transposed ? b[j + ldb * l] : b[l + ldb * j];
    for (int i = 0; i < rows; ++i) {
      const Scalar ai = al[i];
      for (int j = 0; j < cols; ++j) acc[j][i] += ai * bl[j];
    }
  }
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) c[i + ldc * j] = acc[j][i];
}
#endif

}  // namespace detail
}  // namespace ocpgen::linalg
