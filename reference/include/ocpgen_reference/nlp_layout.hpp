#pragma once
// Where each quantity of the multiple-shooting OCP lives in Ipopt's flat vectors.
//
// Variables, stage-wise so that the Jacobian and the KKT matrix are banded:
//   w = [x_0 u_0 sl_0 su_0 | x_1 u_1 sl_1 su_1 | ... | x_N slN suN]
// where sl_k, su_k (nsh each, nshN at N) are the lower and upper slacks of the soft rows.
// Constraints, in the same stage order:
//   x_0 - x0                                   = 0       (nx)
//   for k < N:  h_k(x_k,u_k) (+ sl for soft)   in bounds (nh)
//               h_k[idxsh] - su_k              <= uh     (nsh)
//               Phi(x_k,u_k,p_k) - x_{k+1}     = 0       (nx)
//   terminal:   hN(x_N) (+ slN for soft)       in bounds (nhN)
//               hN[idxshN] - suN               <= uhN    (nshN)
// A soft row i therefore appears twice: as lh_i <= h_i + sl and as h_i - su <= uh_i, which is
// exactly lh - sl <= h <= uh + su with sl, su >= 0 (model.hpp).
#include <array>
#include <ocpgen/model.hpp>

namespace ocpgen::reference {

template <OcpModel M>
struct NlpLayout {
  static constexpr int nx = M::nx, nu = M::nu, N = M::N;
  static constexpr int nh = M::nh, nhN = M::nhN, nsh = M::nsh, nshN = M::nshN;

  // variables
  static constexpr int stage_variables = nx + nu + 2 * nsh;
  static constexpr int terminal_variables = nx + 2 * nshN;
  static constexpr int n = N * stage_variables + terminal_variables;
  static constexpr int x(int k) { return k * stage_variables; }  // k = 0..N
  static constexpr int u(int k) { return x(k) + nx; }            // k < N
  static constexpr int sl(int k) { return k < N ? u(k) + nu : x(N) + nx; }
  static constexpr int su(int k) { return sl(k) + (k < N ? nsh : nshN); }

  // constraint rows
  static constexpr int stage_rows = nh + nsh + nx;
  static constexpr int m = nx + N * stage_rows + nhN + nshN;
  static constexpr int initial_row = 0;
  static constexpr int h_row(int k) { return nx + k * stage_rows; }  // k = 0..N
  static constexpr int soft_upper_row(int k) { return h_row(k) + (k < N ? nh : nhN); }
  static constexpr int continuity_row(int k) { return soft_upper_row(k) + nsh; }  // k < N

  // Jacobian nonzeros: dense blocks on x_k,u_k plus the +-1 entries of slacks and x_{k+1}
  static constexpr int nz = nx + nu;
  static constexpr int stage_jacobian_nonzeros = nh * nz + nsh + nsh * (nz + 1) + nx * nz + nx;
  static constexpr int terminal_jacobian_nonzeros = nhN * nx + nshN + nshN * (nx + 1);
  // d(Lagrangian)/dh of node k's path rows (k = N: terminal) from Ipopt's lambda: a soft row's two
  // rows both differentiate to dh, so their multipliers add.
  template <int rows, int soft, class Idx>
  static std::array<double, rows> path_row_multipliers(int k, const Idx& idxs, const double* lambda) {
    std::array<double, rows> mu{};
    for (int i = 0; i < rows; ++i) mu[i] = lambda[h_row(k) + i];
    for (int j = 0; j < soft; ++j) mu[idxs[j]] += lambda[soft_upper_row(k) + j];
    return mu;
  }

  static constexpr int jacobian_nonzeros = nx + N * stage_jacobian_nonzeros + terminal_jacobian_nonzeros;
};

}  // namespace ocpgen::reference
