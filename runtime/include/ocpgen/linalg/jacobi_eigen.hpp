#pragma once
// Symmetric eigendecomposition A = V diag(lambda) V' by the cyclic Jacobi method (Golub & Van
// Loan, Matrix Computations, 4th ed., sec. 8.5: Algorithm 8.5.1 for each 2 x 2 rotation, 8.5.3 for
// the row-by-row sweeps). Fixed size, in place, no heap and no recursion: the only storage beyond
// A itself is V, so the stack frame is about n^2 scalars (5.4 KB for the aircraft's n = 26 in
// double), where a Householder-QR eigensolver keeps several n x n temporaries. Jacobi is also
// the accurate choice for small eigenvalues (Demmel & Veselic 1992), which decide here whether a
// block is indefinite. Cost: ~6 n^3 flops per sweep, with quadratic convergence after a few sweeps.
#include <Eigen/Core>
#include <cmath>
#include <limits>

namespace ocpgen::linalg {

// Sweeps beyond which Jacobi is declared not converged; quadratic convergence makes ~10 typical
// for n <= 30, so this is only reached by non-finite input.
inline constexpr int jacobi_max_sweeps = 50;

namespace jacobi_detail {

// The rotation (c, s) that zeroes a_pq of the 2 x 2 block [a_pp a_pq; a_pq a_qq] (Golub & Van
// Loan, Algorithm 8.5.1), with t = tan(theta) the smaller root, so |theta| <= pi/4.
template <class Scalar>
void symmetric_schur(Scalar a_pp, Scalar a_pq, Scalar a_qq, Scalar& c, Scalar& s) noexcept {
  const Scalar tau = (a_qq - a_pp) / (Scalar(2) * a_pq);
  const Scalar root = std::sqrt(Scalar(1) + tau * tau);
  const Scalar t = tau >= Scalar(0) ? Scalar(1) / (tau + root) : Scalar(-1) / (root - tau);
  c = Scalar(1) / std::sqrt(Scalar(1) + t * t);
  s = t * c;
}

// Columns p and q of M times the rotation J = [c s; -s c] (rows and columns p, q). On a
// transposed view (Eigen's Transpose is writable) this is rows p and q of J' M.
template <class Matrix, class Scalar>
void rotate_columns(Matrix&& M, int p, int q, Scalar c, Scalar s) noexcept {
  for (int k = 0; k < M.rows(); ++k) {
    const Scalar mp = M(k, p), mq = M(k, q);
    M(k, p) = c * mp - s * mq;
    M(k, q) = s * mp + c * mq;
  }
}

template <class Matrix>
typename Matrix::Scalar off_diagonal_square(const Matrix& A) noexcept {
  typename Matrix::Scalar off = 0;
  for (int j = 0; j < A.cols(); ++j) {
    for (int i = 0; i < A.rows(); ++i) {
      if (i != j) off += A(i, j) * A(i, j);
    }
  }
  return off;
}

}  // namespace jacobi_detail

// Diagonalises the symmetric A in place: on return its diagonal holds the eigenvalues (unsorted)
// and the columns of V the matching orthonormal eigenvectors, A_in = V diag(A) V'. Stops when the
// off-diagonal part is below n times the rounding of A's Frobenius norm. Returns false, with A and
// V partly rotated, if A is not finite (or its norm overflows) or the sweeps run out.
template <class Scalar, int n>
bool jacobi_eigen(Eigen::Matrix<Scalar, n, n>& A, Eigen::Matrix<Scalar, n, n>& V) noexcept {
  using jacobi_detail::rotate_columns;
  V.setIdentity();
  const Scalar norm2 = A.squaredNorm();
  if (!std::isfinite(norm2)) return false;
  const Scalar tol = Scalar(n) * std::numeric_limits<Scalar>::epsilon();
  const Scalar target = tol * tol * norm2;
  for (int sweep = 0; sweep < jacobi_max_sweeps; ++sweep) {
    if (jacobi_detail::off_diagonal_square(A) <= target) return true;
    for (int p = 0; p + 1 < n; ++p) {
      for (int q = p + 1; q < n; ++q) {
        if (A(p, q) == Scalar(0)) continue;
        Scalar c, s;
        jacobi_detail::symmetric_schur(A(p, p), A(p, q), A(q, q), c, s);
        rotate_columns(A, p, q, c, s);              // A J
        rotate_columns(A.transpose(), p, q, c, s);  // J' (A J)
        A(p, q) = A(q, p) = Scalar(0);              // zero by construction, up to rounding
        rotate_columns(V, p, q, c, s);
      }
    }
  }
  return jacobi_detail::off_diagonal_square(A) <= target;
}

}  // namespace ocpgen::linalg
