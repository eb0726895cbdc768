#pragma once
// Register-blocked matrix products for the fixed sizes of the Riccati recursion (column-major
// raw storage, sizes and leading dimensions known at compile time).
//
// Why not Eigen's products: at 22..26 rows Eigen takes its general GEMM path (packing, blocking
// set-up per call) and its lazy product cannot vectorise row counts that are not a multiple of the
// packet size. Here the operands keep rows padded to whole SIMD registers (`padded`, the padding
// rows are zero), so each column tile keeps its accumulators in registers and the compiler
// vectorises the row loop completely (the role of BLASFEO's panel-major kernels, Frison et al.
// 2018, with the sizes fixed instead of packed at run time).
#include <utility>

#include "ocpgen/linalg/detail/gemm_tile.hpp"

namespace ocpgen::linalg {

// c = (c0 if add) + a * b with a (rows x depth), b (depth x cols), c (rows x cols); rows a
// multiple of kRowBlock. With `lower`, c is square in its top `cols` rows and only its lower
// triangle is wanted: the tile of columns W J .. W J + W - 1 (W = kColBlock, or 4) starts at
// the register block holding row W J (rows above it are not written).
template <int rows, int depth, int cols, int lda, int ldb, int ldc, bool lower, bool b_transposed,
          bool add, int ldc0 = ldc, class Scalar>
inline void gemm(const Scalar* __restrict a, const Scalar* __restrict b, const Scalar* c0,
                 Scalar* c) noexcept {
  static_assert(rows % kRowBlock == 0, "rows must be padded to whole registers");
  // 4 columns once 8 would need more than 32 accumulator registers (rows beyond 32: nx = 48 was
  // 5 % slower with 8)
  constexpr int W = rows / kRowBlock * detail::kColBlock <= 32 ? detail::kColBlock : 4;
  [&]<int... J>(std::integer_sequence<int, J...>) {
    (detail::tile<rows - (lower ? W * J / kRowBlock * kRowBlock : 0), depth,
          (cols - W * J < W ? cols - W * J : W), lda, ldb, ldc, b_transposed, add, ldc0>(
         a + (lower ? W * J / kRowBlock * kRowBlock : 0), b + (b_transposed ? W * J : ldb * W * J),
         c0 + (lower ? W * J / kRowBlock * kRowBlock : 0) + ldc0 * W * J,
         c + (lower ? W * J / kRowBlock * kRowBlock : 0) + ldc * W * J),
     ...);
  }(std::make_integer_sequence<int, (cols + W - 1) / W>{});
}

// c (+)= a * b in place.
template <int rows, int depth, int cols, int lda, int ldb, int ldc, bool lower, bool b_transposed,
          bool add, class Scalar>
inline void gemm(const Scalar* __restrict a, const Scalar* __restrict b, Scalar* c) noexcept {
  gemm<rows, depth, cols, lda, ldb, ldc, lower, b_transposed, add>(a, b, c, c);
}

// y (+)= a x with a (rows x depth, leading dimension lda), rows a multiple of kRowBlock.
// The vector forms reorder the sums; with two lanes (SSE2, NEON) they bought little and changed
// the rounding of the ill-conditioned flip QP of tests/qp/data (23 -> 36 iterations), so those
// targets keep the sequential sums.
#if defined(__AVX__)
namespace detail {
// With one column a tile would be one chain of dependent FMAs per register (bound by the FMA
// latency, not its throughput): the depth is split over independent partial sums, as many as
// keep about 12 accumulators in registers (4 with AVX-512's 32 registers).
constexpr int gemv_chains(int packs) {
  if (kRowBlock == 8) return 4;
  return packs >= 12 ? 1 : packs >= 6 ? 2 : packs >= 4 ? 3 : 4;
}
template <int chains, class Pack>
inline Pack sum_chains(const Pack* acc, int stride) noexcept {
  if constexpr (chains == 4) return (acc[0] + acc[stride]) + (acc[2 * stride] + acc[3 * stride]);
  else if constexpr (chains == 3) return (acc[0] + acc[stride]) + acc[2 * stride];
  else if constexpr (chains == 2) return acc[0] + acc[stride];
  else return acc[0];
}
}  // namespace detail

template <int rows, int depth, int lda, bool add, class Scalar>
inline void gemv(const Scalar* __restrict a, const Scalar* __restrict x, Scalar* y) noexcept {
  static_assert(rows % kRowBlock == 0, "rows must be padded to whole registers");
  using Pack = detail::PackOf<Scalar>;
  constexpr int R = rows / kRowBlock, chains = detail::gemv_chains(R);
  Pack acc[chains][R] = {};
  constexpr int whole = depth / chains * chains;
  Pack al;
  for (int l = 0; l < whole; l += chains)
#pragma GCC unroll 4
    for (int s = 0; s < chains; ++s)
#pragma GCC unroll 16
      for (int r = 0; r < R; ++r) {
        detail::load(al, a + lda * (l + s) + kRowBlock * r);
        acc[s][r] += al * x[l + s];
      }
  for (int s = 0; s < depth - whole; ++s)
#pragma GCC unroll 16
    for (int r = 0; r < R; ++r) {
      detail::load(al, a + lda * (whole + s) + kRowBlock * r);
      acc[s][r] += al * x[whole + s];
    }
#pragma GCC unroll 16
  for (int r = 0; r < R; ++r) {
    Pack sum = detail::sum_chains<chains>(&acc[0][r], R);
    if (add) {
      detail::load(al, y + kRowBlock * r);
      sum += al;
    }
    detail::store(y + kRowBlock * r, sum);
  }
}

// y[j] (+)= sum_l a(l, j) x[l] for j < cols: a' x with a (depth x cols, leading dimension lda)
// read in place, one dot product per column. Any row count: it reads the QP's unpadded blocks.
// Whole registers of the column and of x, multiplied lane by lane, then the lanes and the
// remaining rows summed: a sequential sum would run at one FMA latency per row.
template <int depth, int cols, int lda, bool add, class Scalar>
inline void gemv_transposed(const Scalar* __restrict a, const Scalar* __restrict x,
                            Scalar* __restrict y) noexcept {
  constexpr int whole = depth / kRowBlock * kRowBlock;
  for (int j = 0; j < cols; ++j) {
    detail::PackOf<Scalar> acc{}, al, xl;
#pragma GCC unroll 16
    for (int l = 0; l < whole; l += kRowBlock) {
      detail::load(al, a + l + lda * j);
      detail::load(xl, x + l);
      acc += al * xl;
    }
    Scalar s = add ? y[j] : Scalar(0);
    for (int r = 0; r < kRowBlock; ++r) s += acc[r];
    for (int l = whole; l < depth; ++l) s += a[l + lda * j] * x[l];
    y[j] = s;
  }
}
#else
template <int rows, int depth, int lda, bool add, class Scalar>
inline void gemv(const Scalar* __restrict a, const Scalar* __restrict x, Scalar* y) noexcept {
  static_assert(rows % kRowBlock == 0, "rows must be padded to whole registers");
  detail::tile<rows, depth, 1, lda, depth, rows, false, add>(a, x, y, y);
}

// y[j] (+)= sum_l a(l, j) x[l] for j < cols, summed in the order of l (a' x with a read in place).
template <int depth, int cols, int lda, bool add, class Scalar>
inline void gemv_transposed(const Scalar* __restrict a, const Scalar* __restrict x,
                            Scalar* __restrict y) noexcept {
  for (int j = 0; j < cols; ++j) {
    Scalar s = add ? y[j] : Scalar(0);
    for (int l = 0; l < depth; ++l) s += a[l + lda * j] * x[l];
    y[j] = s;
  }
}
#endif

}  // namespace ocpgen::linalg
