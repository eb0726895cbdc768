// The curvature safeguard's heap-free eigensolver (linalg/jacobi_eigen.hpp) and projection
// (linalg/semidefinite_projection.hpp) against Eigen's SelfAdjointEigenSolver on seeded random
// symmetric matrices of the aircraft's block size, and proof that neither allocates: the counting
// operator new, and Eigen's own runtime check (EIGEN_RUNTIME_NO_MALLOC, with assertions on in this
// file so the check is not compiled out in release builds).
#undef NDEBUG
#define EIGEN_RUNTIME_NO_MALLOC
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "allocation_counter.hpp"
#include "ocpgen/linalg/jacobi_eigen.hpp"
#include "ocpgen/linalg/semidefinite_projection.hpp"

namespace {

constexpr int n = 26;  // nx + nu of the aircraft
using Mat = Eigen::Matrix<double, n, n>;

// A symmetric matrix with eigenvalues spread over [-spread, 1], some of them tiny.
Mat random_symmetric(unsigned seed, double spread) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Mat G;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) G(i, j) = uniform(rng);
  }
  Eigen::Matrix<double, n, 1> lambda;
  for (int i = 0; i < n; ++i) lambda(i) = i % 5 == 0 ? 1e-12 * uniform(rng) : (uniform(rng) - 1.0) * 0.5 * spread + 1.0;
  const Eigen::HouseholderQR<Mat> qr(G);
  const Mat Q = qr.householderQ();
  Mat A = Q * lambda.asDiagonal() * Q.transpose();
  return 0.5 * (A + A.transpose());
}

TEST(JacobiEigen, DiagonalisesWithOrthonormalVectorsAndEigensEigenvalues) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Mat A0 = random_symmetric(seed, 1.0 + seed);
    Mat A = A0, V;
    ASSERT_TRUE(ocpgen::linalg::jacobi_eigen(A, V)) << "seed " << seed;
    const double scale = A0.norm();
    EXPECT_LT((V.transpose() * V - Mat::Identity()).norm(), 1e-13) << "seed " << seed;
    EXPECT_LT((V * A.diagonal().asDiagonal() * V.transpose() - A0).norm(), 1e-13 * scale) << "seed " << seed;
    Eigen::Matrix<double, n, 1> mine = A.diagonal();
    std::sort(mine.data(), mine.data() + n);
    const Eigen::SelfAdjointEigenSolver<Mat> eigen(A0);
    EXPECT_LT((mine - eigen.eigenvalues()).cwiseAbs().maxCoeff(), 1e-13 * scale) << "seed " << seed;
  }
}

TEST(JacobiEigen, RefusesNonFiniteInput) {
  Mat A = Mat::Identity(), V;
  A(3, 4) = A(4, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(ocpgen::linalg::jacobi_eigen(A, V));
}

// Eigen's projection, as the safeguard computed it before.
Mat eigen_projection(const Mat& H) {
  const Eigen::SelfAdjointEigenSolver<Mat> eig(H);
  const Mat P = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).asDiagonal() * eig.eigenvectors().transpose();
  return 0.5 * (P + P.transpose());
}

TEST(SemidefiniteProjection, MatchesEigensProjectionAndIsSemidefinite) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Mat H0 = random_symmetric(seed, 3.0);
    Mat H = H0;
    ASSERT_TRUE(ocpgen::linalg::project_to_semidefinite(H)) << "seed " << seed;
    EXPECT_EQ(H, H.transpose());
    EXPECT_LT((H - eigen_projection(H0)).norm(), 1e-12 * H0.norm()) << "seed " << seed;
    const Eigen::SelfAdjointEigenSolver<Mat> after(H);
    EXPECT_GT(after.eigenvalues()(0), -1e-13 * H0.norm()) << "seed " << seed;
  }
}

TEST(SemidefiniteProjection, LeavesASemidefiniteMatrixAsItIs) {
  Mat H = random_symmetric(7, 0.0);  // eigenvalues 1 and tiny ones
  H.diagonal().array() += 1e-9;       // the tiny ones made positive
  const Mat H0 = H;
  EXPECT_FALSE(ocpgen::linalg::project_to_semidefinite(H));
  EXPECT_EQ(H, H0);
}

TEST(SemidefiniteProjection, AllocatesNothing) {
  Mat H = random_symmetric(3, 3.0);
  const long before = ocpgen::testing::allocation_count();
  Eigen::internal::set_is_malloc_allowed(false);
  const bool projected = ocpgen::linalg::project_to_semidefinite(H);
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_TRUE(projected);
  EXPECT_EQ(ocpgen::testing::allocation_count() - before, 0);
}

}  // namespace
