#pragma once
// The order of the collocation unknowns in the LU of the collocation matrix I - h [a_il fx(X_i)].
// Every block has the sparsity of fx, so the order decides the fill-in: the s stages of one state
// are kept next to each other, and the states are taken by increasing number of structural
// nonzeros in their row and column of fx (a minimum-degree heuristic, George & Liu, Computer
// Solution of Large Sparse Positive Definite Systems, 1981, ch. 5). With the model's sparsity
// pattern (M::ode_jacobian_x_col_start / _row, optional) L and U of the aircraft's matrix hold
// 655 nonzeros, against about 1,000 in the natural stage-by-stage order (an estimate on the
// pattern with random values) and 1,936 dense (docs/integrators.md); without a pattern the states
// keep their order. Partial pivoting still chooses the pivots, so any order is correct.
#include <array>

#include "ocpgen/integrators/stage_jacobian.hpp"
#include "ocpgen/model.hpp"

namespace ocpgen {

template <OcpModel M>
constexpr std::array<int, M::nx> fx_degrees() noexcept {
  std::array<int, M::nx> degree{};
  if constexpr (HasOdeJacobianPattern<M>) {
    for (int c = 0; c < M::nx; ++c) {
      for (int k = M::ode_jacobian_x_col_start[c]; k < M::ode_jacobian_x_col_start[c + 1]; ++k) {
        ++degree[M::ode_jacobian_x_row[k]];
        ++degree[c];
      }
    }
  }
  return degree;
}

// result[i * nx + r]: the LU row of stage i of state r.
template <OcpModel M, int s>
constexpr std::array<int, s * M::nx> collocation_unknown_order() noexcept {
  constexpr int nx = M::nx;
  const std::array<int, nx> degree = fx_degrees<M>();
  std::array<int, nx> by_degree{};  // stable insertion sort of the states by degree
  for (int r = 0; r < nx; ++r) {
    int j = r;
    while (j > 0 && degree[by_degree[j - 1]] > degree[r]) {
      by_degree[j] = by_degree[j - 1];
      --j;
    }
    by_degree[j] = r;
  }
  std::array<int, s * nx> unknown{};
  for (int position = 0; position < nx; ++position) {
    for (int i = 0; i < s; ++i) unknown[i * nx + by_degree[position]] = position * s + i;
  }
  return unknown;
}

}  // namespace ocpgen
