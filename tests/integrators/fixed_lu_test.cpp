// FixedLu (the zero-skipping LU of the collocation matrix) solves like a dense LU: random sparse
// matrices whose pivoting swaps rows holding nonzeros of earlier columns of L, several
// right-hand-side widths, residuals near machine precision; a singular matrix gives a non-finite
// solution (the collocation's finiteness check then reports the failure).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <random>

#include "ocpgen/linalg/all_finite.hpp"
#include "ocpgen/linalg/fixed_lu.hpp"

namespace {

constexpr int n = 44;
using Matrix = Eigen::Matrix<double, n, n>;

// About `density` of the entries nonzero, weak diagonal: partial pivoting must swap rows.
Matrix random_sparse(unsigned seed, double density) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0), coin(0.0, 1.0);
  Matrix a = Matrix::Zero();
  for (int c = 0; c < n; ++c) {
    for (int r = 0; r < n; ++r) {
      if (coin(rng) < density) a(r, c) = value(rng);
    }
    a(c, c) += 0.05;
  }
  return a;
}

struct Errors {
  double residual;    // max |A X - B| / (max |A| max |X|)
  double difference;  // max |X - X_dense| / max |X_dense|, X_dense by Eigen's PartialPivLU
};

template <int m>
Errors solve_random_rhs(const Matrix& a, unsigned seed) {
  ocpgen::FixedLu<n> lu;
  for (int c = 0; c < n; ++c) {
    for (int r = 0; r < n; ++r) lu.matrix()[r + c * n] = a(r, c);
  }
  lu.factorise();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Eigen::Matrix<double, n, m> b;
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < n; ++i) b(i, j) = value(rng);
  }
  std::array<double, n * m> x{};
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) x[i * m + j] = b(i, j);
  }
  lu.template solve_in_place<m>(x);
  Eigen::Matrix<double, n, m> X;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) X(i, j) = x[i * m + j];
  }
  const Eigen::Matrix<double, n, m> dense = a.partialPivLu().solve(b);
  return {(a * X - b).cwiseAbs().maxCoeff() / (a.cwiseAbs().maxCoeff() * X.cwiseAbs().maxCoeff()),
          (X - dense).cwiseAbs().maxCoeff() / dense.cwiseAbs().maxCoeff()};
}

TEST(FixedLu, SolvesSparseSystemsThatNeedRowSwaps) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    for (double density : {0.05, 0.2, 0.6}) {
      const Matrix a = random_sparse(seed, density);
      const Errors one = solve_random_rhs<1>(a, seed), many = solve_random_rhs<26>(a, seed);
      EXPECT_LT(one.residual, 1e-14) << "seed " << seed << ", density " << density;
      EXPECT_LT(many.residual, 1e-14) << "seed " << seed << ", density " << density;
      EXPECT_LT(one.difference, 1e-9) << "seed " << seed << ", density " << density;
      EXPECT_LT(many.difference, 1e-9) << "seed " << seed << ", density " << density;
    }
  }
}

TEST(FixedLu, SolvesADenseSystem) {
  const Errors e = solve_random_rhs<3>(random_sparse(99, 1.0), 5);
  EXPECT_LT(e.residual, 1e-14);
  EXPECT_LT(e.difference, 1e-9);
}

TEST(FixedLu, ASingularMatrixGivesANonFiniteSolution) {
  Matrix a = random_sparse(3, 0.3);
  a.col(7).setZero();
  ocpgen::FixedLu<n> lu;
  for (int c = 0; c < n; ++c) {
    for (int r = 0; r < n; ++r) lu.matrix()[r + c * n] = a(r, c);
  }
  lu.factorise();
  std::array<double, n> x{};
  x.fill(1.0);
  lu.solve_in_place<1>(x);
  EXPECT_FALSE(ocpgen::all_finite(x.data(), n));
}

}  // namespace
