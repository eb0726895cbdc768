#pragma once
// Cholesky factorisation and solves for the small (nu x nu) reduced Hessian of a Riccati step,
// with the size fixed at compile time: Eigen's LLT goes through its run-time triangular-solve
// kernels, which cost more than the arithmetic at nu = 4.
#include <Eigen/Core>
#include <cmath>
#include <type_traits>

namespace ocpgen::linalg {

// In place: the lower triangle of a becomes L with L L' = a (upper triangle not read).
// Returns false unless every pivot is positive (a not positive definite, or NaN).
template <int n, class Scalar>
bool cholesky_in_place(Eigen::Matrix<Scalar, n, n>& a) noexcept {
  for (int j = 0; j < n; ++j) {
    Scalar d = a(j, j);
    for (int k = 0; k < j; ++k) d -= a(j, k) * a(j, k);
    if (!(d > 0)) return false;
    d = std::sqrt(d);
    a(j, j) = d;
    for (int i = j + 1; i < n; ++i) {
      Scalar s = a(i, j);
      for (int k = 0; k < j; ++k) s -= a(i, k) * a(j, k);
      a(i, j) = s / d;
    }
  }
  return true;
}

// L L' = a + delta I for the smallest delta of 0, 1e-12 d, 1e-10 d, ..., 1e-6 d (d = max |a_jj|)
// whose pivots are all positive; returns delta, or -1 if none is (a indefinite, or NaN). Why: near
// an interior-point solution the barrier weights reach 1e10 and more, and the Riccati update
// P = H_xx - H_xu H_uu^-1 H_ux loses that many digits to cancellation, so a reduced Hessian that
// is positive definite in exact arithmetic can lose a pivot to rounding (measured on the aircraft
// flip's first RTI QP, tests/qp/data: one 1e-12 relative shift at one stage, after which the IPM
// converges in the iterations it takes without rounding trouble). The shifted matrix only changes
// the Newton step; the convergence test is on the unshifted residuals. In float the shifts are
// 1e-5 d, 1e-3 d and 1e-1 d: the first about as many rounding units as double's, the last because
// float's Riccati recursion loses H_uu's definiteness by more (the aircraft's first RTI QPs).
template <int n, class Scalar>
Scalar cholesky_shifted(const std::type_identity_t<Eigen::Matrix<Scalar, n, n>>& a, Eigen::Matrix<Scalar, n, n>& L) noexcept {
  constexpr bool single = std::is_same_v<Scalar, float>;
  constexpr Scalar first = single ? Scalar(1e-5) : Scalar(1e-12), last = single ? Scalar(1e-1) : Scalar(1e-6);
  L = a;
  if (cholesky_in_place(L)) return 0;
  const Scalar d = a.diagonal().cwiseAbs().maxCoeff();
  for (Scalar delta = first * d; delta <= last * d; delta *= 100) {
    L = a;
    L.diagonal().array() += delta;
    if (cholesky_in_place(L)) return delta;
  }
  return -1;
}

// b <- (L L')^{-1} b. The reciprocal pivots come first: they do not depend on b, so the divisions
// overlap instead of lying on the chain of dependent substitutions.
template <int n, class Scalar>
void cholesky_solve(const Eigen::Matrix<Scalar, n, n>& L, Eigen::Matrix<Scalar, n, 1>& b) noexcept {
  Scalar inv[n];
  for (int i = 0; i < n; ++i) inv[i] = Scalar(1) / L(i, i);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < i; ++j) b(i) -= L(i, j) * b(j);
    b(i) *= inv[i];
  }
  for (int i = n - 1; i >= 0; --i) {
    for (int j = i + 1; j < n; ++j) b(i) -= L(j, i) * b(j);
    b(i) *= inv[i];
  }
}

// X <- X (L L')^{-1} for X with n columns: each column operation is one vector operation over
// all rows (the rows are the nx right-hand sides of the gain K' = -H_xu (L L')^{-1}).
template <int n, int rows, class Scalar>
void cholesky_solve_right(const Eigen::Matrix<Scalar, n, n>& L,
                          Eigen::Matrix<Scalar, rows, n>& X) noexcept {
  for (int i = 0; i < n; ++i) {  // Y L' = X
    for (int j = 0; j < i; ++j) X.col(i) -= L(i, j) * X.col(j);
    X.col(i) *= Scalar(1) / L(i, i);
  }
  for (int i = n - 1; i >= 0; --i) {  // Z L = Y
    for (int j = i + 1; j < n; ++j) X.col(i) -= L(j, i) * X.col(j);
    X.col(i) *= Scalar(1) / L(i, i);
  }
}

}  // namespace ocpgen::linalg
