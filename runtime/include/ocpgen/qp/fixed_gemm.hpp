#pragma once
// Register-blocked matrix products for the fixed sizes of the Riccati recursion (column-major
// raw storage, sizes and leading dimensions known at compile time).
//
// Why not Eigen's products: at 22..26 rows Eigen takes its general GEMM path (packing, blocking
// set-up per call) and its lazy product cannot vectorise row counts that are not a multiple of the
// packet size. Here the operands keep rows padded to whole SIMD registers (`padded`, the padding
// rows are zero), so each 4-column tile keeps its accumulators in registers and the compiler
// vectorises the row loop completely (the role of BLASFEO's panel-major kernels, Frison et al.
// 2018, with the sizes fixed instead of packed at run time).
#include <utility>

namespace ocpgen::qp::kernel {

inline constexpr int kRowBlock = 8;  // doubles per 512-bit register
inline constexpr int padded(int n) { return (n + kRowBlock - 1) / kRowBlock * kRowBlock; }

// c[0:rows, 0:cols] (+)= a[0:rows, 0:depth] * b[0:depth, 0:cols], cols <= 4; b(l, j) is stored at
// b[l + ldb j], or at b[j + ldb l] when b_transposed (b given by its transpose).
template <int rows, int depth, int cols, int lda, int ldb, int ldc, bool b_transposed, bool add>
inline void tile(const double* __restrict a, const double* __restrict b,
                 double* __restrict c) noexcept {
  double acc[cols][rows];
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) acc[j][i] = add ? c[i + ldc * j] : 0.0;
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

// c (+)= a * b with a (rows x depth), b (depth x cols), c (rows x cols); rows a multiple of
// kRowBlock. With `lower`, c is square in its top `cols` rows and only its lower triangle is
// wanted: the tile of columns 4J..4J+3 starts at the register block holding row 4J (rows above
// it are left as they were).
template <int rows, int depth, int cols, int lda, int ldb, int ldc, bool lower, bool b_transposed,
          bool add>
inline void gemm(const double* __restrict a, const double* __restrict b,
                 double* __restrict c) noexcept {
  static_assert(rows % kRowBlock == 0, "rows must be padded to whole registers");
  [&]<int... J>(std::integer_sequence<int, J...>) {
    (tile<rows - (lower ? 4 * J / kRowBlock * kRowBlock : 0), depth,
          (cols - 4 * J < 4 ? cols - 4 * J : 4), lda, ldb, ldc, b_transposed, add>(
         a + (lower ? 4 * J / kRowBlock * kRowBlock : 0), b + (b_transposed ? 4 * J : ldb * 4 * J),
         c + (lower ? 4 * J / kRowBlock * kRowBlock : 0) + ldc * 4 * J),
     ...);
  }(std::make_integer_sequence<int, (cols + 3) / 4>{});
}

// y (+)= a x with a (rows x depth, leading dimension lda), rows a multiple of kRowBlock.
template <int rows, int depth, int lda, bool add>
inline void gemv(const double* __restrict a, const double* __restrict x,
                 double* __restrict y) noexcept {
  static_assert(rows % kRowBlock == 0, "rows must be padded to whole registers");
  tile<rows, depth, 1, lda, depth, rows, false, add>(a, x, y);
}

}  // namespace ocpgen::qp::kernel
