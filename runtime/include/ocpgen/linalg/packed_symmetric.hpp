#pragma once
// A symmetric n x n matrix kept as its packed lower triangle (LAPACK's 'L' packed layout:
// column j holds rows j..n-1, n (n + 1) / 2 entries), and its conversions to and from full
// column-major storage with leading dimension ld (rows beyond n untouched). It holds the QP's cost
// blocks Q_k and the Riccati cost matrices P between the factorisation and the sweeps at a little
// over half the bytes of the full matrix; products unpack it first (full(), or unpack into a
// workspace), so they sum exactly as on the full matrix. Both conversions are unrolled completely
// (every index a constant): as loops over the triangle's columns, with their index arithmetic,
// they cost more than the product they serve.
//
// Element access (i, j) reaches the one stored entry of (i, j) and (j, i): writing (i, j) writes
// both. Assigning or adding a full matrix takes its lower triangle; a matrix that is symmetric only
// to rounding is stored as its lower triangle (what a Cholesky-based solver reads anyway).
#include <Eigen/Core>

namespace ocpgen::linalg {

template <int n>
struct PackedSymmetric {
  using Scalar = double;
  using Full = Eigen::Matrix<double, n, n>;
  static constexpr int size = n * (n + 1) / 2;
  Eigen::Matrix<double, size, 1> lower;

  // full(i, j) for i >= j (column j of the triangle starts at j n - j (j - 1) / 2)
  static constexpr int offset(int j) noexcept { return j * n - j * (j - 1) / 2; }
  static constexpr int index(int i, int j) noexcept {
    return i >= j ? offset(j) + i - j : offset(i) + j - i;
  }
  static constexpr int rows() noexcept { return n; }
  static constexpr int cols() noexcept { return n; }

  double& operator()(int i, int j) noexcept { return lower[index(i, j)]; }
  double operator()(int i, int j) const noexcept { return lower[index(i, j)]; }

  void setZero() noexcept { lower.setZero(); }
  void setIdentity() noexcept {
    lower.setZero();
    for (int j = 0; j < n; ++j) lower[offset(j)] = 1.0;
  }
  void add_to_diagonal(double d) noexcept {
    for (int j = 0; j < n; ++j) lower[offset(j)] += d;
  }

  // The lower triangle of a (its upper one is not read).
  template <class Derived>
  PackedSymmetric& operator=(const Eigen::MatrixBase<Derived>& a) noexcept {
    for (int j = 0; j < n; ++j)
      for (int i = j; i < n; ++i) lower[offset(j) + i - j] = a(i, j);
    return *this;
  }
  template <class Derived>
  PackedSymmetric& operator+=(const Eigen::MatrixBase<Derived>& a) noexcept {
    for (int j = 0; j < n; ++j)
      for (int i = j; i < n; ++i) lower[offset(j) + i - j] += a(i, j);
    return *this;
  }

  // The full matrix, both triangles.
  Full full() const noexcept {
    Full a;
    unpack<n>(a.data());
    return a;
  }
  // A product with the full matrix, summed as Full * x sums.
  template <class Derived>
  auto operator*(const Eigen::MatrixBase<Derived>& x) const noexcept {
    const Full a = full();
    return (a * x).eval();
  }

  // Packs the lower triangle of the full matrix a (the upper one is not read).
  template <int ld>
  void pack(const double* a) noexcept {
#pragma GCC unroll 64
    for (int j = 0; j < n; ++j)
#pragma GCC unroll 64
      for (int i = 0; i < n; ++i)
        if (i >= j) lower[offset(j) + i - j] = a[i + ld * j];
  }

  // Writes both triangles into a.
  template <int ld>
  void unpack(double* __restrict a) const noexcept {
#pragma GCC unroll 64
    for (int j = 0; j < n; ++j)
#pragma GCC unroll 64
      for (int i = 0; i < n; ++i) {
        if (i < j) continue;
        const double v = lower[offset(j) + i - j];
        a[i + ld * j] = v;
        if (i > j) a[j + ld * i] = v;
      }
  }
};

// The checks of linalg/all_finite.hpp, for the QP's field visitors.
template <int n>
bool all_finite(const PackedSymmetric<n>& a) noexcept {
  return !Eigen::numext::isnan((a.lower.array() * 0.0).sum());
}
template <int n>
bool no_nan(const PackedSymmetric<n>& a) noexcept {
  return !a.lower.hasNaN();
}

}  // namespace ocpgen::linalg
