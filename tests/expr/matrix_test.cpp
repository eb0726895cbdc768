// Matrix algebra on expressions, checked numerically through the evaluator.
#include <gtest/gtest.h>

#include <cmath>

#include "expr/evaluator.hpp"
#include "expr/matrix.hpp"

namespace ocpgen::expr {
namespace {

std::vector<double> values(const Matrix& m, const Matrix& vars, const std::vector<double>& at) {
  return evaluate(m.entries(), vars.entries(), at);
}

TEST(Matrix, ColumnMajorIndexingSlicingAndTranspose) {
  Graph g;
  const Matrix A = Matrix::variables(g, "A", 2, 3);
  EXPECT_TRUE(same(A[3], A(1, 1)));
  EXPECT_TRUE(same(A.transpose()(2, 0), A(0, 2)));
  const Matrix b = A.block(0, 1, 2, 2);
  EXPECT_TRUE(same(b(1, 1), A(1, 2)));
  EXPECT_TRUE(same(A.col(2)[1], A(1, 2)));
  EXPECT_TRUE(same(A.row(1)(0, 2), A(1, 2)));
  EXPECT_THROW(A(2, 0), std::invalid_argument);
  EXPECT_THROW(A.block(1, 1, 2, 2), std::invalid_argument);
}

TEST(Matrix, Concatenation) {
  Graph g;
  const Matrix a = Matrix::variables(g, "a", 2), b = Matrix::variables(g, "b", 1);
  const Matrix v = vertcat({a, b});
  EXPECT_EQ(v.rows(), 3);
  EXPECT_TRUE(same(v[2], b[0]));
  const Matrix h = horzcat({a, a});
  EXPECT_EQ(h.cols(), 2);
  EXPECT_TRUE(same(h(1, 1), a[1]));
  EXPECT_TRUE(same(Matrix::from_columns({a, a})(0, 1), a[0]));
  EXPECT_THROW(horzcat({a, b}), std::invalid_argument);
}

TEST(Matrix, ProductsDotCrossNormSkew) {
  Graph g;
  const Matrix A = Matrix::variables(g, "A", 2, 2), w = Matrix::variables(g, "w", 3), v = Matrix::variables(g, "v", 3);
  const Matrix vars = vertcat({A.col(0), A.col(1), w, v});
  const std::vector<double> at = {1, 2, 3, 4, 0.5, -1, 2, 3, 0.25, -2};
  // A = [1 3; 2 4] column-major.
  EXPECT_EQ(values(A * A, vars, at), (std::vector<double>{7, 10, 15, 22}));
  EXPECT_EQ(values(A * Matrix{w[0], w[1]}, vars, at), (std::vector<double>{0.5 - 3, 1 - 4}));
  EXPECT_EQ(values(cross(w, v), vars, at), (std::vector<double>{-1 * -2 - 2 * 0.25, 2 * 3 - 0.5 * -2, 0.5 * 0.25 - -1 * 3}));
  EXPECT_EQ(values(skew(w) * v, vars, at), values(cross(w, v), vars, at));
  EXPECT_DOUBLE_EQ(evaluate({dot(w, v)}, vars.entries(), at)[0], 1.5 - 0.25 - 4);
  EXPECT_DOUBLE_EQ(evaluate({norm(w)}, vars.entries(), at)[0], std::sqrt(0.25 + 1 + 4));
  EXPECT_THROW(A * w, std::invalid_argument);
}

TEST(Matrix, ProductsWithStructuralZerosBuildNoNodes) {
  Graph g;
  const Matrix v = Matrix::variables(g, "v", 3);
  const Matrix r = Matrix::identity(3) * v;
  EXPECT_TRUE(same(r[1], v[1]));
  EXPECT_EQ(count_operations(r.entries()).nodes, 0);
}

}  // namespace
}  // namespace ocpgen::expr
