#pragma once
// The QP data of one node at the iterate (x_k, u_k): Gauss-Newton cost blocks from the residual
// Jacobians, [Q S'; S R] = J' W J and [q; r] = J' W r (Bock 1983; Diehl et al. 2005, sec. 3.2),
// over the generator's sparsity patterns where the model has them; path constraints h + C dx + D du within [lh, uh]; boxes shifted by the iterate. The dynamics'
// rows (b_k, A_k, B_k from the integrator's sensitivities) are the caller's (ocp_nlp.hpp).
#include <array>

#include "ocpgen/linalg/all_finite.hpp"
#include "ocpgen/model.hpp"
#include "ocpgen/qp/ocp_qp.hpp"

namespace ocpgen::nlp {

// The nonzero columns of each row of a residual Jacobian (ny x nw, [Jx Ju]) from the model's
// structural patterns (HasJacobianPatterns), increasing within a row: CSC turned into rows at
// compile time.
template <int ny, int nw, int nnz>
struct RowPattern {
  std::array<int, ny + 1> start{};
  std::array<int, (nnz > 0 ? nnz : 1)> col{};
};

template <int ny, int nx, int nu, auto& x_start, auto& x_row, auto& u_start, auto& u_row>
constexpr auto row_pattern() noexcept {
  constexpr int nnz = x_start[nx] + (nu > 0 ? u_start[nu] : 0);
  RowPattern<ny, nx + nu, nnz> p{};
  const auto each = [&](auto&& f) {  // every structural nonzero (row, column), column by column
    for (int c = 0; c < nx; ++c)
      for (int e = x_start[c]; e < x_start[c + 1]; ++e) f(x_row[e], c);
    if constexpr (nu > 0)
      for (int c = 0; c < nu; ++c)
        for (int e = u_start[c]; e < u_start[c + 1]; ++e) f(u_row[e], nx + c);
  };
  each([&](int r, int) { ++p.start[r + 1]; });
  for (int r = 0; r < ny; ++r) p.start[r + 1] += p.start[r];
  std::array<int, ny + 1> next = p.start;
  each([&](int r, int c) { p.col[next[r]++] = c; });
  return p;
}

// The columns of row i that may be nonzero: the pattern's where the model has one, else those
// whose value is nonzero (NaN is kept). Returns their count.
template <int ny, int nw, class Pattern, class Jacobian>
int row_nonzeros(const Pattern* pattern, const Jacobian& J, int i, std::array<int, nw>& nonzero) noexcept {
  int count = 0;
  if (pattern != nullptr) {
    for (int e = pattern->start[i]; e < pattern->start[i + 1]; ++e) nonzero[count++] = pattern->col[e];
  } else {
    for (int j = 0; j < nw; ++j) {
      if (J(i, j) != 0.0) nonzero[count++] = j;
    }
  }
  return count;
}

// H = J' diag(w) J and g = J' diag(w) r of 1/2 sum_i w_i r_i^2, formed row by row from the
// nonzeros of each row of J (ny x nw): tracking residuals (x - x_ref, u - u_ref) have one nonzero
// per row, so this is a few hundred products where the dense J' W J is ny nw^2. A structural
// nonzero that is zero at this point adds exact zeros, so the pattern and the value scan give the
// same sums. Each product goes to add_h(a, b, t) for both H(a, b) and H(b, a) (a < b), so H is
// exactly symmetric; H starts at zero (the caller's).
template <int ny, int nw, class Pattern, class Jacobian, class AddH>
void gauss_newton(const qp::Vec<ny>& r, const qp::Vec<ny>& w, const Jacobian& J, const Pattern* pattern,
                  AddH&& add_h, qp::Vec<nw>& g) noexcept {
  g.setZero();
  std::array<int, nw> nonzero{};
  for (int i = 0; i < ny; ++i) {
    const int count = row_nonzeros<ny, nw>(pattern, J, i, nonzero);
    for (int a = 0; a < count; ++a) {
      const int ja = nonzero[a];
      const double wJa = w(i) * J(i, ja);
      g(ja) += wJa * r(i);
      add_h(ja, ja, wJa * J(i, ja));
      for (int b = a + 1; b < count; ++b) {
        const double t = wJa * J(i, nonzero[b]);
        add_h(ja, nonzero[b], t);
        add_h(nonzero[b], ja, t);
      }
    }
  }
}

// The models' row patterns of the stage and terminal residual Jacobians, or nullptr (scan).
template <OcpModel M>
const auto* stage_residual_rows() noexcept {
  if constexpr (HasJacobianPatterns<M>) {
    static constexpr auto p =
        row_pattern<M::ny, M::nx, M::nu, M::stage_residual_jacobian_x_col_start, M::stage_residual_jacobian_x_row,
                    M::stage_residual_jacobian_u_col_start, M::stage_residual_jacobian_u_row>();
    return &p;
  } else {
    return static_cast<const RowPattern<M::ny, M::nx + M::nu, 1>*>(nullptr);
  }
}

template <OcpModel M>
const auto* terminal_residual_rows() noexcept {
  if constexpr (HasJacobianPatterns<M>) {
    static constexpr auto p =
        row_pattern<M::nyN, M::nx, 0, M::terminal_residual_jacobian_x_col_start, M::terminal_residual_jacobian_x_row,
                    M::terminal_residual_jacobian_x_col_start, M::terminal_residual_jacobian_x_row>();
    return &p;
  } else {
    return static_cast<const RowPattern<M::nyN, M::nx, 1>*>(nullptr);
  }
}

// The residual Jacobian of one node at a time, held by the caller (not on the stack).
template <OcpModel M>
using ResidualJacobianScratch =
    std::array<double, (M::ny * (M::nx + M::nu) > M::nyN * M::nx ? M::ny * (M::nx + M::nu) : M::nyN * M::nx)>;

// The Gauss-Newton blocks Q_k, S_k, R_k and gradient q_k, r_k of stage k, diag(Q), diag(R) raised
// by `regularisation`; false if the residuals are not finite.
template <OcpModel M, class Qp>
bool stage_cost_blocks(Qp& qp, int k, const double* x, const double* u, const double* p, double regularisation,
                       ResidualJacobianScratch<M>& scratch) noexcept {
  constexpr int ny = M::ny, nx = M::nx, nu = M::nu, nw = nx + nu;
  qp::Vec<ny> r, w;
  Eigen::Map<qp::Mat<ny, nw>> J(scratch.data());  // [Jx Ju]
  M::stage_residual(x, u, p, r.data(), J.data(), J.data() + ny * nx);
  M::stage_weights(p, w.data());
  qp::Vec<nw> g;
  // H = [Q S'; S R] straight into the QP's blocks (its upper-right block S' is not stored)
  auto& Q = qp.Q[k];
  auto& S = qp.S[k];
  auto& R = qp.R[k];
  Q.setZero();
  S.setZero();
  R.setZero();
  gauss_newton<ny, nw>(r, w, J, stage_residual_rows<M>(), [&](int a, int b, double t) {
    if (a < nx && b < nx) {
      if (a >= b) Q(a, b) += t;  // Q is packed: (a, b) and (b, a) are one entry
    }
    else if (a >= nx && b < nx) S(a - nx, b) += t;
    else if (a >= nx) R(a - nx, b - nx) += t;
  }, g);
  qp.q[k] = g.template head<nx>();
  qp.r[k] = g.template tail<nu>();
  Q.add_to_diagonal(regularisation);
  R.diagonal().array() += regularisation;
  return all_finite(r.data(), ny) && all_finite(J.data(), ny * nw) && all_finite(w.data(), ny);
}

template <OcpModel M, class Qp>
bool terminal_cost_blocks(Qp& qp, const double* x, const double* p, double regularisation,
                          ResidualJacobianScratch<M>& scratch) noexcept {
  constexpr int nyN = M::nyN, nx = M::nx, N = M::N;
  qp::Vec<nyN> r, w;
  Eigen::Map<qp::Mat<nyN, nx>> Jx(scratch.data());
  M::terminal_residual(x, p, r.data(), Jx.data());
  M::terminal_weights(p, w.data());
  auto& Q = qp.Q[N];
  Q.setZero();
  gauss_newton<nyN, nx>(r, w, Jx, terminal_residual_rows<M>(), [&](int a, int b, double t) {
    if (a >= b) Q(a, b) += t;
  },
                        qp.q[N]);
  Q.add_to_diagonal(regularisation);
  return all_finite(r.data(), nyN) && all_finite(Jx.data(), nyN * nx) && all_finite(w.data(), nyN);
}

// [lower - v, upper - v]: a box of the step around the iterate's value v.
template <int n, class Idx>
void shift_box(const double* value, const Idx& idx, const qp::Vec<n>& lower, const qp::Vec<n>& upper,
               qp::Vec<n>& step_lower, qp::Vec<n>& step_upper) noexcept {
  for (int i = 0; i < n; ++i) {
    step_lower(i) = lower(i) - value[idx[i]];
    step_upper(i) = upper(i) - value[idx[i]];
  }
}

// Stage k's path rows (values into h), slack weights and boxes; false if not finite.
template <OcpModel M, class Qp>
bool stage_constraint_rows(Qp& qp, int k, const double* x, const double* u, const double* p,
                           std::array<double, M::nh>& h) noexcept {
  constexpr int nh = M::nh;
  qp::Vec<nh> lh, uh;
  M::stage_constraint(x, u, p, h.data(), qp.C[k].data(), qp.D[k].data());
  M::stage_constraint_bounds(p, lh.data(), uh.data());
  for (int i = 0; i < nh; ++i) {
    qp.lg[k](i) = lh(i) - h[i];
    qp.ug[k](i) = uh(i) - h[i];
  }
  M::stage_slack_weights(p, qp.zl[k].data(), qp.zu[k].data(), qp.Zl[k].data(), qp.Zu[k].data());
  qp::Vec<M::nbx> lbx, ubx;
  if (k > 0) {  // x_0 is fixed by the embedding: its bounds are not the QP's business
    M::state_bounds(p, lbx.data(), ubx.data());
    shift_box<M::nbx>(x, M::idxbx, lbx, ubx, qp.lbx[k], qp.ubx[k]);
  }
  qp::Vec<M::nbu> lbu, ubu;
  M::control_bounds(p, lbu.data(), ubu.data());
  shift_box<M::nbu>(u, M::idxbu, lbu, ubu, qp.lbu[k], qp.ubu[k]);
  return all_finite(h.data(), nh) && all_finite(qp.C[k].data(), nh * M::nx) && all_finite(qp.D[k].data(), nh * M::nu);
}

template <OcpModel M, class Qp>
bool terminal_constraint_rows(Qp& qp, const double* x, const double* p, std::array<double, M::nhN>& h) noexcept {
  constexpr int nhN = M::nhN, N = M::N;
  qp::Vec<nhN> lh, uh;
  M::terminal_constraint(x, p, h.data(), qp.CN.data());
  M::terminal_constraint_bounds(p, lh.data(), uh.data());
  for (int i = 0; i < nhN; ++i) {
    qp.lgN(i) = lh(i) - h[i];
    qp.ugN(i) = uh(i) - h[i];
  }
  M::terminal_slack_weights(p, qp.zlN.data(), qp.zuN.data(), qp.ZlN.data(), qp.ZuN.data());
  qp::Vec<M::nbx> lbx, ubx;
  M::state_bounds(p, lbx.data(), ubx.data());
  shift_box<M::nbx>(x, M::idxbx, lbx, ubx, qp.lbx[N], qp.ubx[N]);
  return all_finite(h.data(), nhN) && all_finite(qp.CN.data(), nhN * M::nx);
}

}  // namespace ocpgen::nlp
