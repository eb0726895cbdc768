#pragma once
// The nearest positive semidefinite matrix to a symmetric H in the Frobenius norm: H's
// eigendecomposition with the negative eigenvalues set to 0 (Higham, "Computing a nearest
// symmetric positive semidefinite matrix", Linear Algebra Appl. 103, 1988). Heap-free, on the
// cyclic Jacobi method (jacobi_eigen.hpp); two n x n scalars of stack beyond H.
#include <Eigen/Core>

#include "ocpgen/linalg/jacobi_eigen.hpp"

namespace ocpgen::linalg {

// Replaces H by its projection and returns true if H has a negative eigenvalue; otherwise, or if
// the decomposition fails (H not finite), leaves H as it is and returns false.
template <class Scalar, int n>
bool project_to_semidefinite(Eigen::Matrix<Scalar, n, n>& H) noexcept {
  Eigen::Matrix<Scalar, n, n> A = H, V;
  if (!jacobi_eigen(A, V)) return false;
  bool negative = false;
  for (int k = 0; k < n; ++k) {
    if (A(k, k) < Scalar(0)) {
      negative = true;
      A(k, k) = Scalar(0);
    }
  }
  if (!negative) return false;
  // H = V diag(lambda+) V', one triangle computed and mirrored so H is exactly symmetric.
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      Scalar h = 0;
      for (int k = 0; k < n; ++k) h += V(i, k) * A(k, k) * V(j, k);
      H(i, j) = H(j, i) = h;
    }
  }
  return true;
}

}  // namespace ocpgen::linalg
