#pragma once
// LU with partial pivoting of a fixed-size n x n matrix, PA = LU, that skips exact zeros.
// Right-looking outer-product elimination (Golub & Van Loan, Matrix Computations, 4th ed.,
// Alg. 3.4.1) in LINPACK's layout (dgefa/dgesl): step k swaps rows k and p only right of column
// k - 1, so each column of L stays where step k wrote it and the solve applies swap k just
// before eliminating with column k. Zeros are skipped where they show up during elimination: the
// pivot search lists the nonzero rows of column k and the scaling visits these only, each rank-1
// update runs over the rows between the first and last nonzero of its column of L, a zero in row
// k of U updates nothing, and the nonzeros of L (by column) and U (by row) are kept as lists for
// the solves. The pivots are those of dense partial pivoting (the largest magnitude in the
// column, the first one on ties), so results agree with a dense LU up to rounding. Right-hand
// sides are row-major (n x m), so one row operation is one loop over m contiguous entries. A zero
// pivot is not an error here: the solves then divide by zero and the caller's finiteness check
// reports it.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

namespace ocpgen::linalg {

template <int n, class Scalar = double>
class FixedLu {
 public:
  // The matrix to factorise, column-major: a[r + c * n]. clear() sets it to zero (one contiguous
  // fill: cheaper than visiting the listed nonzeros of L and U one by one); after factorise() it
  // holds L and U.
  std::array<Scalar, n * n>& matrix() noexcept { return lu_; }

  void clear() noexcept { lu_.fill(Scalar(0)); }

  void factorise() noexcept {
    int l_count = 0, u_count = 0;
    for (int k = 0; k < n; ++k) {
      // One pass down column k: the pivot, and the rows holding nonzeros (written where column k
      // of L goes, pending the scaling), so that the scaling visits these rows only.
      l_start_[k] = l_count;
      int p = k;
      Scalar biggest = std::abs(at(k, k));
      for (int i = k + 1; i < n; ++i) {
        const Scalar v = at(i, k);
        if (v == 0) continue;
        l_row_[l_count++] = static_cast<Index>(i);
        if (std::abs(v) > biggest) {
          biggest = std::abs(v);
          p = i;
        }
      }
      pivot_[k] = p;
      if (p != k) {
        for (int j = k; j < n; ++j) std::swap(at(k, j), at(p, j));
      }
      const Scalar pivot = at(k, k);
      inverse_[k] = Scalar(1) / pivot;
      // Multiplying by 1 / pivot is one rounding away from dividing, and much cheaper, unless
      // 1 / pivot is subnormal (pivots above ~4e307) or not finite (a zero pivot).
      multiply_[k] = std::abs(inverse_[k]) >= std::numeric_limits<Scalar>::min() &&
                     std::abs(inverse_[k]) <= std::numeric_limits<Scalar>::max();
      // Column k of L, and [first, end): its rows from the first to the last nonzero. The rows
      // listed above (row p now holds the old diagonal, maybe a zero) are scaled and kept while
      // nonzero (a product can underflow).
      const int listed = l_count;
      l_count = l_start_[k];
      int first = n, end = k + 1;
      if (biggest != 0) {
        for (int e = l_start_[k]; e < listed; ++e) {
          const int i = l_row_[e];
          at(i, k) = multiply_[k] ? at(i, k) * inverse_[k] : at(i, k) / pivot;
          if (at(i, k) != 0) {
            l_row_[l_count++] = static_cast<Index>(i);
            first = first == n ? i : first;
            end = i + 1;
          }
        }
      }
      // Row k of U, and the rank-1 update of the trailing columns it reaches (over a range of
      // rows: the nonzeros of a column of L are close together, and a contiguous loop vectorises).
      u_start_[k] = u_count;
      const Scalar* lk = &lu_[k * n];
      for (int j = k + 1; j < n; ++j) {
        const Scalar ukj = at(k, j);
        if (ukj == 0) continue;
        u_column_[u_count++] = static_cast<Index>(j);
        axpy_range(-ukj, lk, &lu_[j * n], first, end);
      }
    }
    l_start_[n] = l_count;
    u_start_[n] = u_count;
  }

  // Solves A X = B in place; b is row-major n x m: b[i * m + j].
  template <int m>
  void solve_in_place(std::array<Scalar, n * m>& b) const noexcept {
    for (int k = 0; k < n; ++k) {  // L y = P b: swap k, then eliminate with column k of L
      if (pivot_[k] != k) {
        for (int j = 0; j < m; ++j) std::swap(b[k * m + j], b[pivot_[k] * m + j]);
      }
      for (int e = l_start_[k]; e < l_start_[k + 1]; ++e) {
        const int i = l_row_[e];
        axpy<m>(-at(i, k), &b[k * m], &b[i * m]);
      }
    }
    for (int k = n - 1; k >= 0; --k) {  // U x = y, by rows
      for (int e = u_start_[k]; e < u_start_[k + 1]; ++e) {
        const int j = u_column_[e];
        axpy<m>(-at(k, j), &b[j * m], &b[k * m]);
      }
      if (multiply_[k]) {
        for (int j = 0; j < m; ++j) b[k * m + j] *= inverse_[k];
      } else {
        const Scalar ukk = at(k, k);
        for (int j = 0; j < m; ++j) b[k * m + j] /= ukk;
      }
    }
  }

 private:
  Scalar& at(int r, int c) noexcept { return lu_[r + c * n]; }
  Scalar at(int r, int c) const noexcept { return lu_[r + c * n]; }

  // Distinct columns or rows of one array never overlap: __restrict lets the loops vectorise
  // without run-time overlap checks.
  template <int m>
  static void axpy(Scalar alpha, const Scalar* __restrict x, Scalar* __restrict y) noexcept {
    for (int j = 0; j < m; ++j) y[j] += alpha * x[j];
  }
  static void axpy_range(Scalar alpha, const Scalar* __restrict x, Scalar* __restrict y, int first,
                         int end) noexcept {
    for (int i = first; i < end; ++i) y[i] += alpha * x[i];
  }

  std::array<Scalar, n * n> lu_{};
  std::array<int, n> pivot_{};
  std::array<Scalar, n> inverse_{};  // 1 / u_kk
  std::array<bool, n> multiply_{};   // whether to scale by inverse_[k] (else divide by u_kk)
  // Nonzeros of column k of L: rows l_row_[l_start_[k] .. l_start_[k + 1]); of row k of U right
  // of the diagonal: columns u_column_[u_start_[k] .. u_start_[k + 1]).
  // Row and column numbers are below n: the lists (n (n - 1) / 2 entries each, the largest part of
  // this object after the matrix) hold them in the narrowest type that fits.
  using Index = std::conditional_t<(n <= 256), std::uint8_t,
                                   std::conditional_t<(n <= 65536), std::uint16_t, int>>;
  std::array<int, n + 1> l_start_{}, u_start_{};
  std::array<Index, n * (n - 1) / 2> l_row_{}, u_column_{};
};

}  // namespace ocpgen::linalg

namespace ocpgen {
// The integrators name it unqualified.
using linalg::FixedLu;
}  // namespace ocpgen
