#pragma once
// RiccatiIpm: step length, the step itself, and the export of the iterate.
#include <cmath>

#include "ocpgen/qp/riccati_ipm_class.hpp"

namespace ocpgen::qp {

template <Dims dm>
scalar_of<dm> RiccatiIpm<dm>::max_step() const noexcept {
  Scalar a = ineqN_.max_step(1e300);
  for (int k = 0; k < N; ++k) a = ineq_[k].max_step(a);
  return a;
}

template <Dims dm>
scalar_of<dm> RiccatiIpm<dm>::complementarity_after(Scalar alpha) const noexcept {
  Scalar s = ineqN_.complementarity_after(alpha);
  for (int k = 0; k < N; ++k) s += ineq_[k].complementarity_after(alpha);
  return s;
}

// One sum instead of a test per component: a NaN or inf anywhere makes it non-finite (a sum that
// overflows from finite parts is a step of 1e308, a failure as well).
template <Dims dm>
bool RiccatiIpm<dm>::step_finite() const noexcept {
  Scalar s = ineqN_.step_sum();
  for (int k = 0; k < N; ++k)
    s += ineq_[k].step_sum() + du_[k].sum() + dx_[k + 1].sum() + pi_new_[k].sum();
  return std::isfinite(s);
}

template <Dims dm>
void RiccatiIpm<dm>::take_step(Scalar alpha) noexcept {
  for (int k = 0; k < N; ++k) {
    x_[k + 1] += alpha * dx_[k + 1];
    u_[k] += alpha * du_[k];
    pi_[k] += alpha * (pi_new_[k] - pi_[k]);
    ineq_[k].take_step(alpha);
  }
  ineqN_.take_step(alpha);
}

template <Dims dm>
void RiccatiIpm<dm>::export_solution(const OcpQp<dm>& qp, OcpQpSolution<dm>& sol) noexcept {
  Scalar obj = 0;
  for (int k = 0; k < N; ++k) {
    const auto& in = ineq_[k];
    sol.x[k] = x_[k];
    sol.u[k] = u_[k];
    sol.pi[k] = pi_[k];
    const VecC laml = in.ml().cwiseProduct(in.laml), lamu = in.mu().cwiseProduct(in.lamu);
    sol.lam_lbx[k] = laml.template head<dm.nbx>();
    sol.lam_ubx[k] = lamu.template head<dm.nbx>();
    sol.lam_lbu[k] = laml.template segment<dm.nbu>(dm.nbx);
    sol.lam_ubu[k] = lamu.template segment<dm.nbu>(dm.nbx);
    sol.lam_lg[k] = laml.template tail<dm.ng>();
    sol.lam_ug[k] = lamu.template tail<dm.ng>();
    sol.sl[k] = in.reported_sl();
    sol.su[k] = in.reported_su();
    sol.lam_sl[k] = in.msl().cwiseProduct(in.lamsl);
    sol.lam_su[k] = in.msu().cwiseProduct(in.lamsu);
    qp.Q[k].template unpack<nxp>(Pw_.data());  // the factorisation's workspace, free here
    obj += Scalar(0.5) * x_[k].dot(Pw_.template topRows<nx>() * x_[k]) + u_[k].dot(qp.S[k] * x_[k]) +
           Scalar(0.5) * u_[k].dot(qp.R[k] * u_[k]) + qp.q[k].dot(x_[k]) + qp.r[k].dot(u_[k]) +
           in.slack_cost(slack_weights(qp, k));
  }
  sol.x[N] = x_[N];
  const VecCN laml = ineqN_.ml().cwiseProduct(ineqN_.laml), lamu = ineqN_.mu().cwiseProduct(ineqN_.lamu);
  sol.lam_lbx[N] = laml.template head<dm.nbx>();
  sol.lam_ubx[N] = lamu.template head<dm.nbx>();
  sol.lam_lgN = laml.template tail<dm.ngN>();
  sol.lam_ugN = lamu.template tail<dm.ngN>();
  sol.slN = ineqN_.reported_sl();
  sol.suN = ineqN_.reported_su();
  sol.lam_slN = ineqN_.msl().cwiseProduct(ineqN_.lamsl);
  sol.lam_suN = ineqN_.msu().cwiseProduct(ineqN_.lamsu);
  qp.Q[N].template unpack<nxp>(Pw_.data());
  obj += Scalar(0.5) * x_[N].dot(Pw_.template topRows<nx>() * x_[N]) + qp.q[N].dot(x_[N]) +
         ineqN_.slack_cost(terminal_slack_weights(qp));
  sol.objective = obj;
}

}  // namespace ocpgen::qp
