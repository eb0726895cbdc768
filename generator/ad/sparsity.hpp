#pragma once
// Sparse matrices of expressions in compressed-column form (column-major, like every dense output
// of the Model concept). A structural nonzero is an entry whose expression is not the constant 0
// after simplification; constant nonzeros (e.g. d v / d v = 1) are kept as entries.
#include <vector>

#include "expr/graph.hpp"
#include "expr/matrix.hpp"

namespace ocpgen::ad {

struct Sparsity {
  int rows = 0;
  int cols = 0;
  std::vector<int> col_start;  // cols + 1 entries; column j holds entries col_start[j] .. col_start[j+1]-1
  std::vector<int> row;        // row index of each structural nonzero, increasing within a column
  int nnz() const { return static_cast<int>(row.size()); }
  // Position of (i, j) among the nonzeros, or -1 if structurally zero.
  int find(int i, int j) const;
  bool operator==(const Sparsity&) const = default;
};

struct SparseMatrix {
  Sparsity pattern;
  std::vector<expr::Expr> values;  // one per structural nonzero, in pattern order

  // Every entry of a dense matrix that is not the constant 0.
  static SparseMatrix from_dense(const expr::Matrix& dense);
  expr::Matrix to_dense() const;
  SparseMatrix lower_triangle() const;  // entries with row >= col (symmetric matrices)
};

}  // namespace ocpgen::ad
