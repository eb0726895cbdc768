#pragma once
// RtiSolver: the QP at the current iterate (x_k, u_k). Dynamics from the integrator's
// sensitivities, b_k = phi(x_k, u_k) - x_{k+1}; Gauss-Newton cost blocks from the residual
// Jacobians, [Q S'; S R] = J' W J and [q; r] = J' W r (Bock 1983; Diehl et al. 2005, sec. 3.2),
// formed from the nonzeros of J;
// path constraints h + C dx + D du within [lh, uh]; boxes shifted by the iterate. Optionally the
// path rows' curvature is added to the Gauss-Newton blocks (rti_curvature.hpp).
#include <cmath>

#include <array>

#include "ocpgen/rti.hpp"

namespace ocpgen {

namespace rti_detail {

// H = J' diag(w) J and g = J' diag(w) r of 1/2 sum_i w_i r_i^2, formed row by row from the
// nonzeros of each row of J (ny x nw): tracking residuals (x - x_ref, u - u_ref) have one nonzero
// per row, so this is a few hundred products where the dense J' W J is ny nw^2. Each product
// goes to add_h(a, b, t) for both H(a, b) and H(b, a) (a < b), so H is exactly symmetric; H and g
// start at zero (the caller's).
template <int ny, int nw, class Jacobian, class AddH>
void gauss_newton(const qp::Vec<ny>& r, const qp::Vec<ny>& w, const Jacobian& J, AddH&& add_h,
                  qp::Vec<nw>& g) noexcept {
  g.setZero();
  std::array<int, nw> nonzero{};
  for (int i = 0; i < ny; ++i) {
    int count = 0;
    for (int j = 0; j < nw; ++j) {
      if (J(i, j) != 0.0) nonzero[count++] = j;  // NaN is kept
    }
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

}  // namespace rti_detail

template <OcpModel M>
Status RtiSolver<M>::linearise(bool curvature) noexcept {
  curvature_in_qp_ = false;
  curvature_projected_ = false;
  for (int k = 0; k < N; ++k) {
    const Status s = integrator_.integrate(warm_[k], x_[k].data(), u_[k].data(), p_[k].data(),
                                           qp_.b[k].data(), qp_.A[k].data(), qp_.B[k].data());
    if (s != Status::success) return s;
    for (int i = 0; i < nx; ++i) qp_.b[k](i) -= x_[k + 1][i];
    if (!linearise_stage(k)) return Status::numerical_failure;
  }
  if (!linearise_terminal()) return Status::numerical_failure;
  if (curvature) add_constraint_curvature(false);
  return Status::success;
}

// The Gauss-Newton blocks Q_k, S_k, R_k and the gradient q_k, r_k of stage k; false if the
// residuals are not finite.
template <OcpModel M>
bool RtiSolver<M>::stage_cost_blocks(int k) noexcept {
  constexpr int ny = M::ny;
  constexpr int nw = nx + nu;
  const double* p = p_[k].data();
  qp::Vec<ny> r, w;
  Eigen::Map<qp::Mat<ny, nw>> J(residual_jacobian_.data());  // [Jx Ju]
  M::stage_residual(x_[k].data(), u_[k].data(), p, r.data(), J.data(), J.data() + ny * nx);
  M::stage_weights(p, w.data());
  qp::Vec<nw> g;
  // H = [Q S'; S R] straight into the QP's blocks (its upper-right block S' is not stored)
  auto& Q = qp_.Q[k];
  auto& S = qp_.S[k];
  auto& R = qp_.R[k];
  Q.setZero();
  S.setZero();
  R.setZero();
  rti_detail::gauss_newton<ny, nw>(r, w, J, [&](int a, int b, double t) {
    if (a < nx && b < nx) Q(a, b) += t;
    else if (a >= nx && b < nx) S(a - nx, b) += t;
    else if (a >= nx) R(a - nx, b - nx) += t;
  }, g);
  qp_.q[k] = g.template head<nx>();
  qp_.r[k] = g.template tail<nu>();
  qp_.Q[k].diagonal().array() += options_.hessian_regularisation;
  qp_.R[k].diagonal().array() += options_.hessian_regularisation;
  return all_finite(r.data(), ny) && all_finite(J.data(), ny * nw) && all_finite(w.data(), ny);
}

template <OcpModel M>
bool RtiSolver<M>::terminal_cost_blocks() noexcept {
  constexpr int nyN = M::nyN;
  const double* p = p_[N].data();
  qp::Vec<nyN> r, w;
  Eigen::Map<qp::Mat<nyN, nx>> Jx(residual_jacobian_.data());
  M::terminal_residual(x_[N].data(), p, r.data(), Jx.data());
  M::terminal_weights(p, w.data());
  auto& Q = qp_.Q[N];
  Q.setZero();
  rti_detail::gauss_newton<nyN, nx>(r, w, Jx, [&](int a, int b, double t) { Q(a, b) += t; },
                                    qp_.q[N]);
  qp_.Q[N].diagonal().array() += options_.hessian_regularisation;
  return all_finite(r.data(), nyN) && all_finite(Jx.data(), nyN * nx) && all_finite(w.data(), nyN);
}

template <OcpModel M>
bool RtiSolver<M>::linearise_stage(int k) noexcept {
  const double* x = x_[k].data();
  const double* u = u_[k].data();
  const double* p = p_[k].data();
  const bool cost_finite = stage_cost_blocks(k);

  qp::Vec<nh> lh, uh;
  M::stage_constraint(x, u, p, h_[k].data(), qp_.C[k].data(), qp_.D[k].data());
  M::stage_constraint_bounds(p, lh.data(), uh.data());
  for (int i = 0; i < nh; ++i) {
    qp_.lg[k](i) = lh(i) - h_[k][i];
    qp_.ug[k](i) = uh(i) - h_[k][i];
  }
  M::stage_slack_weights(p, qp_.zl[k].data(), qp_.zu[k].data(), qp_.Zl[k].data(), qp_.Zu[k].data());
  if (k > 0) {  // x_0 is fixed by the embedding: its bounds are not the QP's business
    qp::Vec<M::nbx> lb, ub;
    M::state_bounds(p, lb.data(), ub.data());
    for (int i = 0; i < M::nbx; ++i) {
      qp_.lbx[k](i) = lb(i) - x[M::idxbx[i]];
      qp_.ubx[k](i) = ub(i) - x[M::idxbx[i]];
    }
  }
  qp::Vec<M::nbu> lb, ub;
  M::control_bounds(p, lb.data(), ub.data());
  for (int i = 0; i < M::nbu; ++i) {
    qp_.lbu[k](i) = lb(i) - u[M::idxbu[i]];
    qp_.ubu[k](i) = ub(i) - u[M::idxbu[i]];
  }
  return cost_finite && all_finite(h_[k].data(), nh) && all_finite(qp_.C[k].data(), nh * nx) &&
         all_finite(qp_.D[k].data(), nh * nu);
}

template <OcpModel M>
bool RtiSolver<M>::linearise_terminal() noexcept {
  const double* x = x_[N].data();
  const double* p = p_[N].data();
  const bool cost_finite = terminal_cost_blocks();

  qp::Vec<nhN> lh, uh;
  M::terminal_constraint(x, p, hN_.data(), qp_.CN.data());
  M::terminal_constraint_bounds(p, lh.data(), uh.data());
  for (int i = 0; i < nhN; ++i) {
    qp_.lgN(i) = lh(i) - hN_[i];
    qp_.ugN(i) = uh(i) - hN_[i];
  }
  M::terminal_slack_weights(p, qp_.zlN.data(), qp_.zuN.data(), qp_.ZlN.data(), qp_.ZuN.data());
  qp::Vec<M::nbx> lb, ub;
  M::state_bounds(p, lb.data(), ub.data());
  for (int i = 0; i < M::nbx; ++i) {
    qp_.lbx[N](i) = lb(i) - x[M::idxbx[i]];
    qp_.ubx[N](i) = ub(i) - x[M::idxbx[i]];
  }
  return cost_finite && all_finite(hN_.data(), nhN) &&
         all_finite(qp_.CN.data(), nhN * nx);
}

}  // namespace ocpgen
