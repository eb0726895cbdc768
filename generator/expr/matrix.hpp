#pragma once
// Dense matrices of scalar expressions, column-major; a vector is an n x 1 matrix. Every operation
// works entry by entry on Expr, so hash-consing and simplification apply (a product with a
// structurally zero entry builds no node). Size mismatches throw std::invalid_argument.
#include <functional>
#include <initializer_list>
#include <vector>

#include "expr/graph.hpp"

namespace ocpgen::expr {

class Matrix {
 public:
  // Larger matrices throw LimitExceeded (graph.hpp): a model value this size is a mistake.
  static constexpr std::size_t max_entries = 2000000;

  Matrix() = default;
  Matrix(int rows, int cols, Expr fill = Expr());  // every entry = fill (default the literal 0)
  // A column vector from its entries. Beware: Matrix{3, 3} is the vector (3, 3); use Matrix(3, 3).
  Matrix(std::initializer_list<Expr> column);  // NOLINT: implicit, so {a, b, c} is a vector
  static Matrix column(std::vector<Expr> entries);
  static Matrix from_columns(const std::vector<Matrix>& columns);  // each column an n x 1 matrix
  static Matrix from_rows(int rows, int cols, const std::vector<Expr>& row_major);
  static Matrix identity(int n);
  // A fresh matrix of variables named name[i] (vector) or name[i,j] (matrix), column-major.
  static Matrix variables(Graph& graph, const std::string& name, int rows, int cols = 1);

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int size() const { return rows_ * cols_; }
  bool is_vector() const { return cols_ == 1; }

  Expr& operator()(int i, int j);
  const Expr& operator()(int i, int j) const;
  Expr& operator[](int k);              // column-major linear index
  const Expr& operator[](int k) const;
  const std::vector<Expr>& entries() const { return entries_; }  // column-major

  Matrix block(int row, int col, int rows, int cols) const;
  Matrix segment(int start, int length) const;  // vectors: entries start .. start+length-1
  Matrix col(int j) const;
  Matrix row(int i) const;                      // 1 x cols
  Matrix transpose() const;
  Matrix map(const std::function<Expr(const Expr&)>& f) const;  // elementwise

 private:
  int rows_ = 0;
  int cols_ = 0;
  std::vector<Expr> entries_;
};

Matrix vertcat(const std::vector<Matrix>& blocks);
Matrix horzcat(const std::vector<Matrix>& blocks);

Matrix operator+(const Matrix& a, const Matrix& b);
Matrix operator-(const Matrix& a, const Matrix& b);
Matrix operator-(const Matrix& a);
Matrix operator*(const Matrix& a, const Matrix& b);  // matrix product (also matrix-vector)
Matrix operator*(const Expr& s, const Matrix& a);    // scalar times matrix
Matrix operator*(const Matrix& a, const Expr& s);
Matrix operator/(const Matrix& a, const Expr& s);
Matrix elementwise_product(const Matrix& a, const Matrix& b);

Expr dot(const Matrix& a, const Matrix& b);   // sum of entrywise products (any equal shapes)
Matrix cross(const Matrix& a, const Matrix& b);  // 3-vectors
Expr squared_norm(const Matrix& a);
Expr norm(const Matrix& a);                   // Frobenius / Euclidean; d norm at 0 is not finite
Matrix skew(const Matrix& w);                 // skew(w) * v = cross(w, v)
Expr sum(const Matrix& a);

}  // namespace ocpgen::expr
