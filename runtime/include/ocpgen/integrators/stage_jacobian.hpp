#pragma once
// fx = df/dx and fu = df/du at one collocation stage point, as lists of nonzeros (row, column,
// value), so that assembling the collocation matrix and forming fx S touch only the nonzeros.
// A generated model gives its structural pattern (M::ode_jacobian_x_col_start / _row,
// M::ode_jacobian_u_col_start / _row, compressed columns) and the values in pattern order
// (M::ode_jacobian_nonzeros): the lists are then the pattern, known at compile time. Any other
// model (the hand-written test models) is evaluated densely by M::ode_jacobian and its nonzero
// entries are collected at run time.
#include <array>
#include <cstddef>

#include "ocpgen/model.hpp"

namespace ocpgen {

template <class M>
concept HasOdeJacobianPattern =
    requires(const scalar_t<M>* in, scalar_t<M>* out) {
      M::ode_jacobian_x_col_start[0];
      M::ode_jacobian_x_row[0];
      M::ode_jacobian_u_col_start[0];
      M::ode_jacobian_u_row[0];
      { M::ode_jacobian_nonzeros(in, in, in, out, out, out) } noexcept;
    };

namespace stage_jacobian_detail {
// The column of every entry of a compressed-column pattern.
template <std::size_t nnz, std::size_t ncol_plus_1>
constexpr std::array<int, nnz> columns_of(const std::array<int, ncol_plus_1>& col_start) noexcept {
  std::array<int, nnz> col{};
  for (std::size_t c = 0; c + 1 < ncol_plus_1; ++c) {
    for (int k = col_start[c]; k < col_start[c + 1]; ++k) col[static_cast<std::size_t>(k)] = static_cast<int>(c);
  }
  return col;
}
}  // namespace stage_jacobian_detail

template <OcpModel M, bool pattern = HasOdeJacobianPattern<M>>
class StageJacobian;

// The model's compile-time pattern.
template <OcpModel M>
class StageJacobian<M, true> {
 public:
  using Scalar = scalar_t<M>;
  static constexpr int x_count = static_cast<int>(M::ode_jacobian_x_row.size());
  static constexpr int u_count = static_cast<int>(M::ode_jacobian_u_row.size());

  // f (nx) and the nonzeros of fx, fu at (x, u, p).
  void evaluate(const Scalar* x, const Scalar* u, const Scalar* p, Scalar* f) noexcept {
    M::ode_jacobian_nonzeros(x, u, p, f, x_value_.data(), u_value_.data());
  }
  int x_row(int k) const noexcept { return M::ode_jacobian_x_row[k]; }
  int x_col(int k) const noexcept { return x_col_[k]; }
  Scalar x_value(int k) const noexcept { return x_value_[k]; }
  int u_row(int k) const noexcept { return M::ode_jacobian_u_row[k]; }
  int u_col(int k) const noexcept { return u_col_[k]; }
  Scalar u_value(int k) const noexcept { return u_value_[k]; }

 private:
  static constexpr std::array<int, x_count> x_col_ =
      stage_jacobian_detail::columns_of<x_count>(M::ode_jacobian_x_col_start);
  static constexpr std::array<int, u_count> u_col_ =
      stage_jacobian_detail::columns_of<u_count>(M::ode_jacobian_u_col_start);
  std::array<Scalar, x_count> x_value_{};
  std::array<Scalar, u_count> u_value_{};
};

// Dense evaluation, nonzeros collected at run time (column by column).
template <OcpModel M>
class StageJacobian<M, false> {
 public:
  using Scalar = scalar_t<M>;
  void evaluate(const Scalar* x, const Scalar* u, const Scalar* p, Scalar* f) noexcept {
    M::ode_jacobian(x, u, p, f, dense_x_.data(), dense_u_.data());
    x_count = collect(dense_x_.data(), M::nx, x_);
    u_count = collect(dense_u_.data(), M::nu, u_);
  }
  int x_row(int k) const noexcept { return x_[k].row; }
  int x_col(int k) const noexcept { return x_[k].col; }
  Scalar x_value(int k) const noexcept { return x_[k].value; }
  int u_row(int k) const noexcept { return u_[k].row; }
  int u_col(int k) const noexcept { return u_[k].col; }
  Scalar u_value(int k) const noexcept { return u_[k].value; }

  int x_count = 0, u_count = 0;

 private:
  struct Entry {
    int row = 0, col = 0;
    Scalar value = 0;
  };

  template <std::size_t n>
  static int collect(const Scalar* dense, int cols, std::array<Entry, n>& out) noexcept {
    int count = 0;
    for (int c = 0; c < cols; ++c) {
      for (int r = 0; r < M::nx; ++r) {
        const Scalar v = dense[r + c * M::nx];
        if (v != 0) out[static_cast<std::size_t>(count++)] = {r, c, v};  // NaN is kept
      }
    }
    return count;
  }

  std::array<Scalar, M::nx * M::nx> dense_x_{};
  std::array<Scalar, M::nx * M::nu> dense_u_{};
  std::array<Entry, M::nx * M::nx> x_{};
  std::array<Entry, M::nx * M::nu> u_{};
};

}  // namespace ocpgen
