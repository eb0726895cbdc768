#include "expr/matrix.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <string>

namespace ocpgen::expr {
namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("Matrix: ") + what);
}

Matrix zip(const Matrix& a, const Matrix& b, Expr (*f)(const Expr&, const Expr&)) {
  require(a.rows() == b.rows() && a.cols() == b.cols(), "entrywise operation on different shapes");
  Matrix r(a.rows(), a.cols());
  for (int k = 0; k < a.size(); ++k) r[k] = f(a[k], b[k]);
  return r;
}

}  // namespace

Matrix::Matrix(int rows, int cols, Expr fill) : rows_(rows), cols_(cols) {
  require(rows >= 0 && cols >= 0, "negative size");
  if (static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols) > max_entries)
    throw LimitExceeded(fmt::format("a {} x {} matrix is larger than the limit of {} entries", rows, cols, max_entries));
  entries_.assign(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols), fill);
}

Matrix::Matrix(std::initializer_list<Expr> column)
    : rows_(static_cast<int>(column.size())), cols_(1), entries_(column) {}

Matrix Matrix::column(std::vector<Expr> entries) {
  Matrix m;
  m.rows_ = static_cast<int>(entries.size());
  m.cols_ = 1;
  m.entries_ = std::move(entries);
  return m;
}

Matrix Matrix::from_columns(const std::vector<Matrix>& columns) { return horzcat(columns); }

Matrix Matrix::from_rows(int rows, int cols, const std::vector<Expr>& row_major) {
  require(static_cast<int>(row_major.size()) == rows * cols, "from_rows: wrong number of entries");
  Matrix m(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) m(i, j) = row_major[static_cast<std::size_t>(i * cols + j)];
  return m;
}

Matrix Matrix::identity(int n) {
  Matrix m(n, n);
  for (int i = 0; i < n; ++i) m(i, i) = Expr(1.0);
  return m;
}

Matrix Matrix::variables(Graph& graph, const std::string& name, int rows, int cols) {
  Matrix m(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i)
      m(i, j) = graph.variable(cols == 1 ? name + "[" + std::to_string(i) + "]"
                                         : name + "[" + std::to_string(i) + "," + std::to_string(j) + "]");
  return m;
}

Expr& Matrix::operator()(int i, int j) {
  require(i >= 0 && i < rows_ && j >= 0 && j < cols_, "index out of range");
  return entries_[static_cast<std::size_t>(j * rows_ + i)];
}
const Expr& Matrix::operator()(int i, int j) const { return const_cast<Matrix&>(*this)(i, j); }
Expr& Matrix::operator[](int k) {
  require(k >= 0 && k < size(), "index out of range");
  return entries_[static_cast<std::size_t>(k)];
}
const Expr& Matrix::operator[](int k) const { return const_cast<Matrix&>(*this)[k]; }

Matrix Matrix::block(int row, int col, int rows, int cols) const {
  require(row >= 0 && col >= 0 && rows >= 0 && cols >= 0 && row + rows <= rows_ && col + cols <= cols_,
          "block out of range");
  Matrix m(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) m(i, j) = (*this)(row + i, col + j);
  return m;
}

Matrix Matrix::segment(int start, int length) const {
  require(is_vector(), "segment of a non-vector");
  return block(start, 0, length, 1);
}
Matrix Matrix::col(int j) const { return block(0, j, rows_, 1); }
Matrix Matrix::row(int i) const { return block(i, 0, 1, cols_); }

Matrix Matrix::transpose() const {
  Matrix m(cols_, rows_);
  for (int j = 0; j < cols_; ++j)
    for (int i = 0; i < rows_; ++i) m(j, i) = (*this)(i, j);
  return m;
}

Matrix Matrix::map(const std::function<Expr(const Expr&)>& f) const {
  Matrix m(rows_, cols_);
  for (int k = 0; k < size(); ++k) m[k] = f(entries_[static_cast<std::size_t>(k)]);
  return m;
}

Matrix vertcat(const std::vector<Matrix>& blocks) {
  int rows = 0;
  const int cols = blocks.empty() ? 0 : blocks.front().cols();
  for (const Matrix& b : blocks) {
    require(b.cols() == cols, "vertcat of different column counts");
    rows += b.rows();
  }
  Matrix m(rows, cols);
  int r0 = 0;
  for (const Matrix& b : blocks) {
    for (int j = 0; j < cols; ++j)
      for (int i = 0; i < b.rows(); ++i) m(r0 + i, j) = b(i, j);
    r0 += b.rows();
  }
  return m;
}

Matrix horzcat(const std::vector<Matrix>& blocks) {
  std::vector<Matrix> transposed;
  for (const Matrix& b : blocks) transposed.push_back(b.transpose());
  return vertcat(transposed).transpose();
}

Matrix operator+(const Matrix& a, const Matrix& b) { return zip(a, b, [](const Expr& x, const Expr& y) { return x + y; }); }
Matrix operator-(const Matrix& a, const Matrix& b) { return zip(a, b, [](const Expr& x, const Expr& y) { return x - y; }); }
Matrix operator-(const Matrix& a) { return a.map([](const Expr& x) { return -x; }); }
Matrix elementwise_product(const Matrix& a, const Matrix& b) {
  return zip(a, b, [](const Expr& x, const Expr& y) { return x * y; });
}

Matrix operator*(const Matrix& a, const Matrix& b) {
  require(a.cols() == b.rows(), "product of incompatible shapes");
  Matrix m(a.rows(), b.cols());
  for (int j = 0; j < b.cols(); ++j)
    for (int i = 0; i < a.rows(); ++i) {
      Expr s;
      for (int k = 0; k < a.cols(); ++k) s = s + a(i, k) * b(k, j);
      m(i, j) = s;
    }
  return m;
}

Matrix operator*(const Expr& s, const Matrix& a) { return a.map([&](const Expr& x) { return s * x; }); }
Matrix operator*(const Matrix& a, const Expr& s) { return a.map([&](const Expr& x) { return x * s; }); }
Matrix operator/(const Matrix& a, const Expr& s) { return a.map([&](const Expr& x) { return x / s; }); }

Expr dot(const Matrix& a, const Matrix& b) { return sum(elementwise_product(a, b)); }

Matrix cross(const Matrix& a, const Matrix& b) {
  require(a.size() == 3 && b.size() == 3 && a.is_vector() && b.is_vector(), "cross of non-3-vectors");
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Expr squared_norm(const Matrix& a) { return dot(a, a); }
Expr norm(const Matrix& a) { return sqrt(squared_norm(a)); }

Matrix skew(const Matrix& w) {
  require(w.size() == 3 && w.is_vector(), "skew of a non-3-vector");
  return Matrix::from_rows(3, 3, {0.0, -w[2], w[1], w[2], 0.0, -w[0], -w[1], w[0], 0.0});
}

Expr sum(const Matrix& a) {
  Expr s;
  for (const Expr& e : a.entries()) s = s + e;
  return s;
}

}  // namespace ocpgen::expr
