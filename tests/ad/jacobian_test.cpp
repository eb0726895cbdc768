// Sparse Jacobians and Hessians, their structure, and J * S over structural nonzeros.
#include <gtest/gtest.h>

#include "ad/derivatives.hpp"
#include "expr/evaluator.hpp"

namespace ocpgen::ad {
namespace {

using expr::Evaluator;
using expr::Graph;
using expr::Matrix;

TEST(Jacobian, PatternHoldsOnlyStructuralNonzeros) {
  Graph g;
  const Matrix x = Matrix::variables(g, "x", 4);
  const std::vector<Expr> f = {x[0] * x[1], sin(x[2]), x[3] - x[3] + x[0], 2.0};
  const SparseMatrix J = jacobian(f, x.entries());
  EXPECT_EQ(J.pattern.rows, 4);
  EXPECT_EQ(J.pattern.cols, 4);
  EXPECT_EQ(J.pattern.nnz(), 4);  // (0,0) (2,0) (0,1) (1,2); x3 cancels; row 3 is constant
  EXPECT_GE(J.pattern.find(0, 0), 0);
  EXPECT_GE(J.pattern.find(2, 0), 0);
  EXPECT_GE(J.pattern.find(0, 1), 0);
  EXPECT_GE(J.pattern.find(1, 2), 0);
  EXPECT_EQ(J.pattern.find(2, 3), -1);
  EXPECT_EQ(jacobian_sparsity(f, x.entries()), J.pattern);
}

TEST(Jacobian, ProductWithSensitivitiesSkipsStructuralZeros) {
  Graph g;
  const Matrix x = Matrix::variables(g, "x", 3), S = Matrix::variables(g, "S", 3, 2);
  const std::vector<Expr> f = {x[0] * x[0], x[1] * x[2], exp(x[2])};
  const SparseMatrix J = jacobian(f, x.entries());
  const Matrix JS = multiply(J, S);
  const Matrix dense = J.to_dense() * S;
  const std::vector<Expr> in = expr::vertcat({x, Matrix::column(S.entries())}).entries();
  const std::vector<double> at = {0.5, -1.0, 2.0, 1, 2, 3, 4, 5, 6};
  const std::vector<double> a = Evaluator(JS.entries(), in)(at), b = Evaluator(dense.entries(), in)(at);
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_DOUBLE_EQ(a[k], b[k]);
  // 5 structural nonzeros of J times 2 columns: 10 products, 2 sums (row 1 has two terms).
  EXPECT_LE(expr::count_operations(JS.entries()).nodes - expr::count_operations(J.values).nodes, 10 + 2);
  // A sparse S skips its zeros too.
  Matrix Ssparse(3, 2);
  Ssparse(0, 0) = S(0, 0);
  const SparseMatrix P = multiply(J, SparseMatrix::from_dense(Ssparse));
  EXPECT_EQ(P.pattern.nnz(), 1);
}

TEST(Hessian, SparsityIsSymmetricAndExcludesLinearTerms) {
  Graph g;
  const Matrix x = Matrix::variables(g, "x", 3);
  const std::vector<Expr> f = {x[0] * x[1] + x[2], sin(x[1])};
  const Sparsity s = hessian_sparsity(f, x.entries());
  EXPECT_EQ(s.nnz(), 3);  // (0,1), (1,0), (1,1)
  EXPECT_GE(s.find(0, 1), 0);
  EXPECT_GE(s.find(1, 0), 0);
  EXPECT_GE(s.find(1, 1), 0);
  EXPECT_EQ(s.find(2, 2), -1);
  const SparseMatrix H = hessian(f, {1.0, 1.0}, x.entries());
  EXPECT_EQ(H.lower_triangle().pattern.nnz(), 2);
}

}  // namespace
}  // namespace ocpgen::ad
