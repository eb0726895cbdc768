#include "ad/sparsity.hpp"

#include <algorithm>

namespace ocpgen::ad {

int Sparsity::find(int i, int j) const {
  if (j < 0 || j >= cols) return -1;
  const auto begin = row.begin() + col_start[static_cast<std::size_t>(j)];
  const auto end = row.begin() + col_start[static_cast<std::size_t>(j) + 1];
  const auto it = std::lower_bound(begin, end, i);
  return it != end && *it == i ? static_cast<int>(it - row.begin()) : -1;
}

SparseMatrix SparseMatrix::from_dense(const expr::Matrix& dense) {
  SparseMatrix s;
  s.pattern.rows = dense.rows();
  s.pattern.cols = dense.cols();
  s.pattern.col_start.push_back(0);
  for (int j = 0; j < dense.cols(); ++j) {
    for (int i = 0; i < dense.rows(); ++i) {
      if (dense(i, j).is_constant(0.0)) continue;
      s.pattern.row.push_back(i);
      s.values.push_back(dense(i, j));
    }
    s.pattern.col_start.push_back(s.pattern.nnz());
  }
  return s;
}

expr::Matrix SparseMatrix::to_dense() const {
  expr::Matrix m(pattern.rows, pattern.cols);
  for (int j = 0; j < pattern.cols; ++j)
    for (int k = pattern.col_start[static_cast<std::size_t>(j)]; k < pattern.col_start[static_cast<std::size_t>(j) + 1]; ++k)
      m(pattern.row[static_cast<std::size_t>(k)], j) = values[static_cast<std::size_t>(k)];
  return m;
}

SparseMatrix SparseMatrix::lower_triangle() const {
  expr::Matrix m = to_dense();
  for (int j = 0; j < m.cols(); ++j)
    for (int i = 0; i < std::min(j, m.rows()); ++i) m(i, j) = expr::Expr(0.0);
  return from_dense(m);
}

}  // namespace ocpgen::ad
