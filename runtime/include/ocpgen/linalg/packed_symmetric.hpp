#pragma once
// A symmetric n x n matrix kept as its packed lower triangle (LAPACK's 'L' packed layout:
// column j holds rows j..n-1, n (n + 1) / 2 entries), and its conversions to and from full
// column-major storage with leading dimension ld (rows beyond n untouched). Holds a Riccati cost
// matrix between the factorisation and the sweeps at a little over half the bytes of the padded
// full matrix; the products unpack it first, so they sum exactly as on the full matrix. Both
// conversions are unrolled completely (every index a constant): as loops over the triangle's
// columns, with their index arithmetic, they cost more than the product they serve.
#include <Eigen/Core>

namespace ocpgen::linalg {

template <int n, class Scalar = double>
struct PackedSymmetric {
  static constexpr int size = n * (n + 1) / 2;
  Eigen::Matrix<Scalar, size, 1> lower;

  // full(i, j) for i >= j (column j of the triangle starts at j n - j (j - 1) / 2)
  static constexpr int offset(int j) noexcept { return j * n - j * (j - 1) / 2; }

  // Packs the lower triangle of the full matrix a (the upper one is not read).
  template <int ld>
  void pack(const Scalar* a) noexcept {
#pragma GCC unroll 64
    for (int j = 0; j < n; ++j)
#pragma GCC unroll 64
      for (int i = 0; i < n; ++i)
        if (i >= j) lower[offset(j) + i - j] = a[i + ld * j];
  }

  // Writes both triangles into a.
  template <int ld>
  void unpack(Scalar* __restrict a) const noexcept {
#pragma GCC unroll 64
    for (int j = 0; j < n; ++j)
#pragma GCC unroll 64
      for (int i = 0; i < n; ++i) {
        if (i < j) continue;
        const Scalar v = lower[offset(j) + i - j];
        a[i + ld * j] = v;
        if (i > j) a[j + ld * i] = v;
      }
  }
};

}  // namespace ocpgen::linalg
