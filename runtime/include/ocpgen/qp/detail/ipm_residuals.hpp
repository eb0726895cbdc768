#pragma once
// RiccatiIpm: residuals of the iterate, the primal infeasibility certificate, cost gradients.
#include <algorithm>
#include <cmath>

#include "ocpgen/qp/riccati_ipm_class.hpp"

namespace ocpgen::qp {

template <Dims dm>
void RiccatiIpm<dm>::evaluate_residuals(const OcpQp<dm>& qp) noexcept {
  Scalar stat = 0.0, eq = 0.0, ineq = 0.0, comp = 0.0, ray_residual = 0.0;
  for (int k = 0; k < N; ++k) {
    const VecJ Jz = stage_product(qp, k, u_[k], x_[k]);
    ineq_[k].residuals(stage_rows(qp, k, x_[k], u_[k], Jz), stage_bounds(qp, k));
    e_[k] = x_[k + 1] - qp.b[k] - Jz.template head<nx>();
    stage_cost_gradient(qp, k);
    eq = std::max(eq, e_[k].cwiseAbs().maxCoeff());
    ineq = std::max(ineq, ineq_[k].primal_residual_max());
    comp = std::max(comp, ineq_[k].complementarity_max());
    stat = std::max(stat, ineq_[k].slack_stationarity_max(slack_weights(qp, k)));
    // Lagrangian gradient, with the multiplier part lam_u - lam_l as gamma before linearisation
    const VecC dual = ineq_[k].lamu - ineq_[k].laml;
    Vec<nzp> r;
    jacobian_transposed(qp, k, pi_[k].data(), dual.data() + dm.nbx + dm.nbu, r);
    for (int i = 0; i < dm.nbu; ++i) r(qp.idxbu[k](i)) += dual(dm.nbx + i);
    if (k > 0) {
      r.template segment<nx>(xo) -= pi_[k - 1];
      for (int i = 0; i < dm.nbx; ++i) r(xo + qp.idxbx[k](i)) += dual(i);
    }
    // the multiplier part J' y alone, before the cost gradient: see infeasibility_certified
    ray_residual += r.template head<nu>().cwiseAbs().sum();
    if (k > 0) ray_residual += r.template segment<nx>(xo).cwiseAbs().sum();
    r.template head<nu>() += f0_[k].template head<nu>();
    r.template segment<nx>(xo) += f0_[k].template tail<nx>();
    stat = std::max(stat, r.template head<nu>().cwiseAbs().maxCoeff());
    if (k > 0) stat = std::max(stat, r.template segment<nx>(xo).cwiseAbs().maxCoeff());
  }
  ineqN_.residuals(terminal_rows(qp, x_[N]), terminal_bounds(qp));
  ineq = std::max(ineq, ineqN_.primal_residual_max());
  comp = std::max(comp, ineqN_.complementarity_max());
  stat = std::max(stat, ineqN_.slack_stationarity_max(terminal_slack_weights(qp)));
  {
    const VecCN dual = ineqN_.lamu - ineqN_.laml;
    qp.Q[N].template unpack<nxp>(Pw_.data());  // free until the factorisation
    f0N_.noalias() = Pw_.template topRows<nx>() * x_[N];
    f0N_ += qp.q[N];
    VecX rx = -pi_[N - 1];
    if constexpr (dm.ngN > 0) rx.noalias() += qp.CN.transpose() * dual.template tail<dm.ngN>();
    for (int i = 0; i < dm.nbx; ++i) rx(qp.idxbx[N](i)) += dual(i);
    ray_residual += rx.cwiseAbs().sum();
    rx += f0N_;
    stat = std::max(stat, rx.cwiseAbs().maxCoeff());
  }
  Scalar comp_sum = ineqN_.complementarity_sum();
  for (int k = 0; k < N; ++k) comp_sum += ineq_[k].complementarity_sum();
  // Ipopt's dual scaling s_d = max(100, mean |multiplier|) / 100 (Waechter & Biegler 2006, eq. 5)
  Scalar dual_sum = ineqN_.dual_sum();
  for (int k = 0; k < N; ++k) dual_sum += pi_[k].cwiseAbs().sum() + ineq_[k].dual_sum();
  ray_residual_ = ray_residual;
  stats_.res_stat = stat;
  stats_.stat_scale = std::max(Scalar(1), dual_sum / (N * nx + n_ineq_) / Scalar(100));
  stats_.res_eq = eq;
  stats_.res_ineq = ineq;
  stats_.res_comp = comp;
  stats_.mu = n_ineq_ > 0 ? comp_sum / n_ineq_ : Scalar(0);
}

// Primal infeasibility certificate (Farkas' lemma; the test of Wright 1997, ch. 9, and of OSQP,
// Stellato et al. 2020, sec. 3.4, applied to the multiplier iterate instead of its difference).
// For multipliers y = (pi, lam_l, lam_u, lam_sl, lam_su) with lam >= 0, the constraint part of the
// Lagrangian (ocp_qp.hpp) is affine in the free variables z = (u, x_1..N, sl, su):
//   L_y(z) = r'z + ray,  r = J'y (the stationarity residual without the cost gradient),
//   ray = sum_k pi_k'b_k + pi_0'A_0 x0 + (lam_u - lam_l)'C_0 x0 + sum lam_l'lb - lam_u'ub,
// and L_y(z) <= 0 at every feasible z. Hence no feasible z has |z|_inf < ray / |r|_1: with the
// radius beyond infeasibility_radius times the problem size the QP is declared infeasible. On an
// infeasible QP the interior-point multipliers grow along such a ray while |r| stays of the size
// of the cost gradient, so the radius grows with them. Soft rows enter r through their slacks
// (slack_ray_residual) and can never make the test fire.
template <Dims dm>
bool RiccatiIpm<dm>::infeasibility_certified(const OcpQp<dm>& qp) const noexcept {
  if (!(options_.infeasibility_radius > 0)) return false;
  Scalar ray = ineqN_.ray_value(terminal_bounds(qp)) + pi_[0].dot(qp.A[0] * qp.x0);
  Scalar residual = ray_residual_ + ineqN_.slack_ray_residual();
  Scalar size = std::max({data_size_, x_[N].cwiseAbs().maxCoeff(), ineqN_.slack_max()});
  if constexpr (dm.ng > 0) {
    const auto& in = ineq_[0];
    const VecC dual = in.mu().cwiseProduct(in.lamu) - in.ml().cwiseProduct(in.laml);
    ray += dual.template tail<dm.ng>().dot(qp.C[0] * qp.x0);
  }
  for (int k = 0; k < N; ++k) {
    ray += pi_[k].dot(qp.b[k]) + ineq_[k].ray_value(stage_bounds(qp, k));
    residual += ineq_[k].slack_ray_residual();
    size = std::max({size, x_[k].cwiseAbs().maxCoeff(), u_[k].cwiseAbs().maxCoeff(),
                     ineq_[k].slack_max()});
  }
  return ray > 0 && ray > Scalar(options_.infeasibility_radius) * size * residual;
}

// f0 = [R S; S' Q] [u; x] + [r; q] at the iterate, read from the QP's own blocks, column by column
// (each entry sums over u, then x).
template <Dims dm>
void RiccatiIpm<dm>::stage_cost_gradient(const OcpQp<dm>& qp, int k) noexcept {
  VecU fu = VecU::Zero();
  VecX fx = VecX::Zero();
  for (int l = 0; l < nu; ++l) {
    fu += qp.R[k].col(l) * u_[k](l);
    fx += qp.S[k].row(l).transpose() * u_[k](l);
  }
  qp.Q[k].template unpack<nxp>(Pw_.data());  // free until the factorisation
  for (int l = 0; l < nx; ++l) {
    fu += qp.S[k].col(l) * x_[k](l);
    fx += Pw_.col(l).template head<nx>() * x_[k](l);
  }
  f0_[k].template head<nu>() = fu + qp.r[k];
  f0_[k].template tail<nx>() = fx + qp.q[k];
}

}  // namespace ocpgen::qp
