#pragma once
// RiccatiIpm: iterative refinement of the Newton step through the stored Riccati factorisation
// (Wilkinson's refinement, Higham 2002, ch. 12; mixed precision as Moler 1967 and Carson & Higham
// 2018). The condensed system solved by solve_newton is, per stage k (z = [u; x], x_0 fixed),
//   Hbar_k dz_k + g_k + [B A]' pi_k - [0; pi_{k-1}] = 0,   dx_{k+1} = A dx_k + B du_k - e_k,
// with Hbar_k = [R S; S' Q] + J_c' diag(w) J_c (J_c the stacked rows of stage_inequalities.hpp)
// and g_k = stage_gradient. In float the Riccati factors lose the small part of Hbar once the
// barrier weights w pass about 1 / sqrt(epsilon), and the step stops solving this system: its
// residual, not the iterate, is where the stationarity residual stalls. One pass forms the
// residual stage by stage in Wide (double for a float solver: the products are formed from the
// QP's blocks term by term, so w dc and the cost part are not rounded together), solves for the
// correction with the same K, P and H_uu factors (a backward sweep fed the residual, a forward
// pass that adds the correction) and recovers the inequality steps from the refined dz. Nothing
// the size of a QP solution is stored: the residual of a stage is formed where the backward
// sweep needs it, and the sweep's vectors reuse p_ and kff_, free once solve_newton is done.
#include <type_traits>

#include "ocpgen/qp/riccati_ipm_class.hpp"

namespace ocpgen::qp {

namespace refinement {

// y += M x for a column-major block M, column by column in T (no temporary copy of M).
template <class T, class M, class X, class Y>
void add_product(const M& m, const X& x, Y& y) noexcept {
  for (int l = 0; l < m.cols(); ++l) y += m.col(l).template cast<T>() * T(x(l));
}

// y += M' x for a column-major block M.
template <class T, class M, class X, class Y>
void add_transposed_product(const M& m, const X& x, Y& y) noexcept {
  for (int l = 0; l < m.cols(); ++l) y(l) += m.col(l).template cast<T>().dot(x);
}

// y += Q x for a packed symmetric Q.
template <class T, class P, class X, class Y>
void add_symmetric_product(const P& q, const X& x, Y& y) noexcept {
  for (int j = 0; j < P::rows(); ++j) {
    y(j) += T(q.lower[P::offset(j)]) * x(j);
    for (int i = j + 1; i < P::rows(); ++i) {
      const T v = T(q.lower[P::offset(j) + i - j]);
      y(i) += v * x(j);
      y(j) += v * x(i);
    }
  }
}

// The step of an inequality component (StageInequalities' dt, dlam, ds, dlam_s).
template <class In>
struct InequalityStep {
  typename In::VecC dtl, dtu, dlaml, dlamu;
  typename In::VecS dsl, dsu, dlamsl, dlamsu;
};
template <class In>
InequalityStep<In> step_of(const In& in) noexcept {
  return {in.dtl, in.dtu, in.dlaml, in.dlamu, in.dsl, in.dsu, in.dlamsl, in.dlamsu};
}

// The inequality step for rows moved from dc_old (where `in` holds the step) to dc_new. recover is
// affine in dc, but the corrector's constant part reads the predictor's step, which the first
// recover has replaced: the corrector adds the change of the predictor form (same linear part,
// a constant that cancels) to the step it holds.
template <class In, class Dc, class Weights, class Scalar>
void recover_moved(In& in, const Dc& dc_old, const Dc& dc_new, Scalar sigma_mu, bool corrector,
                   const Weights& wt) noexcept {
  if (!corrector) {
    in.recover(dc_new, sigma_mu, false, wt);
    return;
  }
  const InequalityStep<In> kept = step_of(in);
  in.recover(dc_old, sigma_mu, false, wt);
  const InequalityStep<In> base = step_of(in);
  in.recover(dc_new, sigma_mu, false, wt);
  in.dtl = kept.dtl + (in.dtl - base.dtl);
  in.dtu = kept.dtu + (in.dtu - base.dtu);
  in.dlaml = kept.dlaml + (in.dlaml - base.dlaml);
  in.dlamu = kept.dlamu + (in.dlamu - base.dlamu);
  in.dsl = kept.dsl + (in.dsl - base.dsl);
  in.dsu = kept.dsu + (in.dsu - base.dsu);
  in.dlamsl = kept.dlamsl + (in.dlamsl - base.dlamsl);
  in.dlamsu = kept.dlamsu + (in.dlamsu - base.dlamsu);
}

}  // namespace refinement

// The residual of the condensed Newton system's stationarity rows of stage k < N at the current
// step (du_, dx_, pi_new_), in T; its x rows are zero for k = 0 (x_0 is no unknown). g_k enters as
// f0 + J_c' gamma, folded into the rows' term J_c' (diag(w) J_c dz + gamma).
template <Dims dm>
template <class T>
auto RiccatiIpm<dm>::newton_residual(const OcpQp<dm>& qp, int k) const noexcept -> qp::Vec<nz, T> {
  using refinement::add_product, refinement::add_transposed_product;
  const qp::Vec<nu, T> du = du_[k].template cast<T>();
  const qp::Vec<nx, T> dx = dx_[k].template cast<T>();
  qp::Vec<nz, T> r = f0_[k].template cast<T>();
  auto ru = r.template head<nu>();
  auto rx = r.template tail<nx>();
  add_product<T>(qp.R[k], du, ru);
  add_product<T>(qp.S[k], dx, ru);
  add_transposed_product<T>(qp.S[k], du, rx);
  refinement::add_symmetric_product<T>(qp.Q[k], dx, rx);
  const auto& w = ineq_[k].w;
  const auto& gamma = ineq_[k].gamma;
  for (int i = 0; i < dm.nbu; ++i) {
    const int j = qp.idxbu[k](i);
    ru(j) += T(w(dm.nbx + i)) * du(j) + T(gamma(dm.nbx + i));
  }
  for (int i = 0; i < dm.nbx; ++i) {
    const int j = qp.idxbx[k](i);
    rx(j) += T(w(i)) * dx(j) + T(gamma(i));
  }
  if constexpr (dm.ng > 0) {
    qp::Vec<dm.ng, T> y = qp::Vec<dm.ng, T>::Zero();
    add_product<T>(qp.D[k], du, y);
    add_product<T>(qp.C[k], dx, y);
    y = y.cwiseProduct(w.template tail<dm.ng>().template cast<T>()) +
        gamma.template tail<dm.ng>().template cast<T>();
    add_transposed_product<T>(qp.D[k], y, ru);
    add_transposed_product<T>(qp.C[k], y, rx);
  }
  const qp::Vec<nx, T> pi = pi_new_[k].template cast<T>();
  add_transposed_product<T>(qp.B[k], pi, ru);
  add_transposed_product<T>(qp.A[k], pi, rx);
  if (k == 0) {
    rx.setZero();
  } else {
    rx -= pi_new_[k - 1].template cast<T>();
  }
  return r;
}

// The terminal stationarity rows: Hbar_N dx_N + g_N - pi_{N-1}, in T.
template <Dims dm>
template <class T>
auto RiccatiIpm<dm>::terminal_newton_residual(const OcpQp<dm>& qp) const noexcept -> qp::Vec<nx, T> {
  const qp::Vec<nx, T> dx = dx_[N].template cast<T>();
  qp::Vec<nx, T> r = f0N_.template cast<T>() - pi_new_[N - 1].template cast<T>();
  refinement::add_symmetric_product<T>(qp.Q[N], dx, r);
  const auto& w = ineqN_.w;
  const auto& gamma = ineqN_.gamma;
  for (int i = 0; i < dm.nbx; ++i) {
    const int j = qp.idxbx[N](i);
    r(j) += T(w(i)) * dx(j) + T(gamma(i));
  }
  if constexpr (dm.ngN > 0) {
    qp::Vec<dm.ngN, T> y = qp::Vec<dm.ngN, T>::Zero();
    refinement::add_product<T>(qp.CN, dx, y);
    y = y.cwiseProduct(w.template tail<dm.ngN>().template cast<T>()) +
        gamma.template tail<dm.ngN>().template cast<T>();
    refinement::add_transposed_product<T>(qp.CN, y, r);
  }
  return r;
}

// The dynamics residual A dx_k + B du_k - e_k - dx_{k+1} of the step, in T.
template <Dims dm>
template <class T>
auto RiccatiIpm<dm>::dynamics_newton_residual(const OcpQp<dm>& qp, int k) const noexcept
    -> qp::Vec<nx, T> {
  qp::Vec<nx, T> r = -(e_[k].template cast<T>() + dx_[k + 1].template cast<T>());
  refinement::add_product<T>(qp.B[k], du_[k], r);
  refinement::add_product<T>(qp.A[k], dx_[k], r);
  return r;
}

// The backward sweep of solve_newton for the correction: its right-hand side is the residual
// (gradient rows r_z, dynamics e = -r_d), its value-function gradients go to p_, its feedforward
// terms to kff_.
template <Dims dm>
template <class T>
void RiccatiIpm<dm>::refinement_backward(const OcpQp<dm>& qp) noexcept {
  p_[N] = terminal_newton_residual<T>(qp).template cast<Scalar>();
  Vec<nzp> gz;
  for (int k = N - 1; k >= 0; --k) {
    const VecX rd = dynamics_newton_residual<T>(qp, k).template cast<Scalar>();
    const VecZ rz = newton_residual<T>(qp, k).template cast<Scalar>();
    Vec<nxp> Prd;
    Pnext_[k].template unpack<nxp>(Pw_.data());
    linalg::gemv<nxp, nx, nxp, false>(Pw_.data(), rd.data(), Prd.data());
    const VecX v = p_[k + 1] + Prd.template head<nx>();
    jacobian_transposed(qp, k, v.data(), nullptr, gz);
    const VecU rbar = gz.template head<nu>() + rz.template head<nu>();
    kff_[k] = -rbar;
    linalg::cholesky_solve(Lr_[k], kff_[k]);
    if (k == 0) break;
    Vec<nxp> Kr;
    linalg::gemv<nxp, nu, nxp, false>(Kt_[k].data(), rbar.data(), Kr.data());
    p_[k] = gz.template segment<nx>(xo) + rz.template tail<nx>() + Kr.template head<nx>();
  }
}

// The forward pass for the correction, added to the step: the refined dx_{k+1} is formed from the
// refined (du_k, dx_k) through the dynamics rows themselves, so its change is the correction
// A ddx + B ddu + r_d; then the inequality steps for the refined dz.
template <Dims dm>
void RiccatiIpm<dm>::refinement_forward(const OcpQp<dm>& qp) noexcept {
  VecX ddx = VecX::Zero();
  VecX dx_old = dx_[0];
  for (int k = 0; k < N; ++k) {
    const VecC dc_old = stage_rows(qp, k, dx_old, du_[k]);
    du_[k].noalias() += kff_[k] + Kt_[k].template topRows<nx>().transpose().lazyProduct(ddx);
    const VecJ Jdz = stage_product(qp, k, du_[k], dx_[k]);
    dx_old = dx_[k + 1];
    dx_[k + 1] = Jdz.template head<nx>() - e_[k];
    ddx = dx_[k + 1] - dx_old;
    refinement::recover_moved(ineq_[k], dc_old, stage_rows(qp, k, dx_[k], du_[k], Jdz), sigma_mu_,
                              corrector_, slack_weights(qp, k));
    Vec<nxp> Pddx;
    Pnext_[k].template unpack<nxp>(Pw_.data());
    linalg::gemv<nxp, nx, nxp, false>(Pw_.data(), ddx.data(), Pddx.data());
    pi_new_[k] += p_[k + 1] + Pddx.template head<nx>();
  }
  refinement::recover_moved(ineqN_, terminal_rows(qp, dx_old), terminal_rows(qp, dx_[N]), sigma_mu_,
                            corrector_, terminal_slack_weights(qp));
}

// IpmOptions::refinement_steps passes over the step of the latest solve_newton, the residual in
// double when options_.refinement_wide. A float solver only: in double the step solves its system
// to rounding already (a pass leaves the U-turn QPs' iterations unchanged and moves those of the
// flip's shifted factorisation), and the pass's frames would put the double firmware image's
// default path over its 8 KB stack (docs/precision.md).
template <Dims dm>
void RiccatiIpm<dm>::refine_newton(const OcpQp<dm>& qp) noexcept {
  if constexpr (!std::is_same_v<Scalar, double>) {
    for (int pass = 0; pass < options_.refinement_steps; ++pass) {
      if (options_.refinement_wide) {
        refinement_backward<double>(qp);
      } else {
        refinement_backward<Scalar>(qp);
      }
      refinement_forward(qp);
    }
  } else {
    static_cast<void>(qp);
  }
}

}  // namespace ocpgen::qp
