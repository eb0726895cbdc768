#pragma once
// RiccatiIpm: the right-hand side sweep and the forward pass of one Newton step.

#include "ocpgen/qp/riccati_ipm_class.hpp"

namespace ocpgen::qp {

// Stage k's cost gradient (f0, from evaluate_residuals) plus J' gamma (gamma from the latest
// linearise), without the dynamics multipliers; formed where the backward sweep reads it.
template <Dims dm>
auto RiccatiIpm<dm>::stage_gradient(const OcpQp<dm>& qp, int k) const noexcept -> VecZ {
  const VecC& g = ineq_[k].gamma;
  VecZ gz = f0_[k];
  if constexpr (dm.ng > 0) {
    VecU ju;
    VecX jx;
    linalg::gemv_transposed<dm.ng, nu, dm.ng, false>(qp.D[k].data(), g.data() + dm.nbx + dm.nbu,
                                                     ju.data());
    linalg::gemv_transposed<dm.ng, nx, dm.ng, false>(qp.C[k].data(), g.data() + dm.nbx + dm.nbu,
                                                     jx.data());
    gz.template head<nu>() += ju;
    gz.template tail<nx>() += jx;
  }
  for (int i = 0; i < dm.nbu; ++i) gz(qp.idxbu[k](i)) += g(dm.nbx + i);
  if (k == 0) return gz;
  for (int i = 0; i < dm.nbx; ++i) gz(nu + qp.idxbx[k](i)) += g(i);
  return gz;
}

template <Dims dm>
auto RiccatiIpm<dm>::terminal_gradient(const OcpQp<dm>& qp) const noexcept -> VecX {
  const VecCN& g = ineqN_.gamma;
  VecX gN = f0N_;
  if constexpr (dm.ngN > 0) gN.noalias() += qp.CN.transpose() * g.template tail<dm.ngN>();
  for (int i = 0; i < dm.nbx; ++i) gN(qp.idxbx[N](i)) += g(i);
  return gN;
}

// Right-hand side sweep and forward pass: the step (dx, du) and the new dynamics multipliers.
template <Dims dm>
void RiccatiIpm<dm>::solve_newton(const OcpQp<dm>& qp) noexcept {
  p_[N] = terminal_gradient(qp);
  VecX v;
  Vec<nzp> gz;
  for (int k = N - 1; k >= 0; --k) {
    // value-function gradient at dx_{k+1} = A dx + B du - e: P (-e) + p (P is symmetric)
    v = p_[k + 1] - Pe_[k];
    jacobian_transposed(qp, k, v.data(), nullptr, gz);
    const VecZ g = stage_gradient(qp, k);
    gz.template head<nu>() += g.template head<nu>();
    const VecU rbar = gz.template head<nu>();
    kff_[k] = -rbar;
    linalg::cholesky_solve(Lr_[k], kff_[k]);
    if (k == 0) break;
    Vec<nxp> Kr;  // K' rbar
    linalg::gemv<nxp, nu, nxp, false>(Kt_[k].data(), rbar.data(), Kr.data());
    p_[k] = gz.template segment<nx>(xo) + g.template tail<nx>() + Kr.template head<nx>();
  }
  dx_[0].setZero();
  for (int k = 0; k < N; ++k) {
    du_[k] = kff_[k];
    du_[k].noalias() += Kt_[k].template topRows<nx>().transpose().lazyProduct(dx_[k]);
    // e_ is x_{k+1} - A x - B u - b, so the linearised dynamics give dx_{k+1} = A dx + B du - e
    const VecJ Jdz = stage_product(qp, k, du_[k], dx_[k]);
    dx_[k + 1] = Jdz.template head<nx>() - e_[k];
    ineq_[k].recover(stage_rows(qp, k, dx_[k], du_[k], Jdz), sigma_mu_, corrector_, slack_weights(qp, k));
    Vec<nxp> Pdx;
    Pnext_[k].template unpack<nxp>(Pw_.data());
    linalg::gemv<nxp, nx, nxp, false>(Pw_.data(), dx_[k + 1].data(), Pdx.data());
    pi_new_[k] = p_[k + 1] + Pdx.template head<nx>();
  }
  {
    VecCN dc;
    for (int i = 0; i < dm.nbx; ++i) dc(i) = dx_[N](qp.idxbx[N](i));
    if constexpr (dm.ngN > 0) dc.template tail<dm.ngN>().noalias() = qp.CN * dx_[N];
    ineqN_.recover(dc, sigma_mu_, corrector_, terminal_slack_weights(qp));
  }
}

}  // namespace ocpgen::qp
