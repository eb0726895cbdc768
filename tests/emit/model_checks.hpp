#pragma once
// Checks any generated Model must pass, for the hand-built test problem and the committed aircraft
// alike: each value-only function writes what the full function writes as its value, and each
// Jacobian pattern is well-formed and holds every nonzero of the dense Jacobian.
#include <gtest/gtest.h>

#include <array>
#include <ocpgen/model.hpp>
#include <string>
#include <vector>

namespace ocpgen::test {

// A compressed-column pattern of a rows x cols matrix: column starts from 0 to nnz, strictly
// increasing rows in range within each column.
template <std::size_t ncs, std::size_t nnz>
void expect_valid_pattern(const std::array<int, ncs>& col_start, const std::array<int, nnz>& row, int rows,
                          const std::string& what) {
  ASSERT_GE(ncs, 1u) << what;
  EXPECT_EQ(col_start.front(), 0) << what;
  EXPECT_EQ(col_start.back(), static_cast<int>(nnz)) << what;
  for (std::size_t j = 0; j + 1 < ncs; ++j) {
    EXPECT_LE(col_start[j], col_start[j + 1]) << what << " column " << j;
    for (int k = col_start[j]; k < col_start[j + 1]; ++k) {
      EXPECT_GE(row[static_cast<std::size_t>(k)], 0) << what;
      EXPECT_LT(row[static_cast<std::size_t>(k)], rows) << what;
      if (k > col_start[j]) {
        EXPECT_LT(row[static_cast<std::size_t>(k - 1)], row[static_cast<std::size_t>(k)]) << what;
      }
    }
  }
}

// Every entry of the dense column-major `J` (rows x cols) outside the pattern is exactly zero.
// Returns how many entries inside the pattern are nonzero at this point.
template <std::size_t ncs, std::size_t nnz>
int expect_nonzeros_inside(const std::vector<double>& J, const std::array<int, ncs>& col_start,
                           const std::array<int, nnz>& row, int rows, const std::string& what) {
  std::vector<bool> inside(J.size(), false);
  for (std::size_t j = 0; j + 1 < ncs; ++j)
    for (int k = col_start[j]; k < col_start[j + 1]; ++k)
      inside[static_cast<std::size_t>(row[static_cast<std::size_t>(k)]) + j * static_cast<std::size_t>(rows)] = true;
  int nonzero_inside = 0;
  for (std::size_t e = 0; e < J.size(); ++e) {
    if (inside[e]) {
      nonzero_inside += J[e] != 0.0 ? 1 : 0;
      continue;
    }
    EXPECT_EQ(J[e], 0.0) << what << " row " << e % static_cast<std::size_t>(rows) << " column " << e / static_cast<std::size_t>(rows);
  }
  return nonzero_inside;
}

template <class M>
  requires OcpModel<M> && HasValueFunctions<M>
void expect_value_functions_match(const double* x, const double* u, const double* p) {
  std::vector<double> full(M::ny), alone(M::ny, -1.0), Jx(M::ny * M::nx), Ju(M::ny * M::nu);
  M::stage_residual(x, u, p, full.data(), Jx.data(), Ju.data());
  M::stage_residual_value(x, u, p, alone.data());
  EXPECT_EQ(alone, full) << "stage_residual_value";
  full.assign(M::nyN, 0.0), alone.assign(M::nyN, -1.0), Jx.resize(M::nyN * M::nx);
  M::terminal_residual(x, p, full.data(), Jx.data());
  M::terminal_residual_value(x, p, alone.data());
  EXPECT_EQ(alone, full) << "terminal_residual_value";
  full.assign(M::nh, 0.0), alone.assign(M::nh, -1.0), Jx.resize(M::nh * M::nx), Ju.resize(M::nh * M::nu);
  M::stage_constraint(x, u, p, full.data(), Jx.data(), Ju.data());
  M::stage_constraint_value(x, u, p, alone.data());
  EXPECT_EQ(alone, full) << "stage_constraint_value";
  full.assign(M::nhN, 0.0), alone.assign(M::nhN, -1.0), Jx.resize(M::nhN * M::nx);
  M::terminal_constraint(x, p, full.data(), Jx.data());
  M::terminal_constraint_value(x, p, alone.data());
  EXPECT_EQ(alone, full) << "terminal_constraint_value";
}

template <class M>
  requires OcpModel<M> && HasJacobianPatterns<M>
void expect_valid_patterns() {
  expect_valid_pattern(M::stage_residual_jacobian_x_col_start, M::stage_residual_jacobian_x_row, M::ny, "dr/dx");
  expect_valid_pattern(M::stage_residual_jacobian_u_col_start, M::stage_residual_jacobian_u_row, M::ny, "dr/du");
  expect_valid_pattern(M::terminal_residual_jacobian_x_col_start, M::terminal_residual_jacobian_x_row, M::nyN, "drN/dx");
  expect_valid_pattern(M::stage_constraint_jacobian_x_col_start, M::stage_constraint_jacobian_x_row, M::nh, "dh/dx");
  expect_valid_pattern(M::stage_constraint_jacobian_u_col_start, M::stage_constraint_jacobian_u_row, M::nh, "dh/du");
  expect_valid_pattern(M::terminal_constraint_jacobian_x_col_start, M::terminal_constraint_jacobian_x_row, M::nhN, "dhN/dx");
}

// The dense Jacobians at (x, u, p) have no nonzero outside the patterns; returns the number of
// pattern entries that are nonzero here (summed over the six Jacobians).
template <class M>
  requires OcpModel<M> && HasJacobianPatterns<M>
int expect_jacobians_inside_patterns(const double* x, const double* u, const double* p) {
  std::vector<double> v(std::max({M::ny, M::nyN, M::nh, M::nhN})), Jx(M::ny * M::nx), Ju(M::ny * M::nu);
  M::stage_residual(x, u, p, v.data(), Jx.data(), Ju.data());
  int nonzero = expect_nonzeros_inside(Jx, M::stage_residual_jacobian_x_col_start, M::stage_residual_jacobian_x_row, M::ny, "dr/dx");
  nonzero += expect_nonzeros_inside(Ju, M::stage_residual_jacobian_u_col_start, M::stage_residual_jacobian_u_row, M::ny, "dr/du");
  Jx.assign(M::nyN * M::nx, 0.0);
  M::terminal_residual(x, p, v.data(), Jx.data());
  nonzero += expect_nonzeros_inside(Jx, M::terminal_residual_jacobian_x_col_start, M::terminal_residual_jacobian_x_row, M::nyN, "drN/dx");
  Jx.assign(M::nh * M::nx, 0.0), Ju.assign(M::nh * M::nu, 0.0);
  M::stage_constraint(x, u, p, v.data(), Jx.data(), Ju.data());
  nonzero += expect_nonzeros_inside(Jx, M::stage_constraint_jacobian_x_col_start, M::stage_constraint_jacobian_x_row, M::nh, "dh/dx");
  nonzero += expect_nonzeros_inside(Ju, M::stage_constraint_jacobian_u_col_start, M::stage_constraint_jacobian_u_row, M::nh, "dh/du");
  Jx.assign(M::nhN * M::nx, 0.0);
  M::terminal_constraint(x, p, v.data(), Jx.data());
  nonzero += expect_nonzeros_inside(Jx, M::terminal_constraint_jacobian_x_col_start, M::terminal_constraint_jacobian_x_row, M::nhN, "dhN/dx");
  return nonzero;
}

}  // namespace ocpgen::test
