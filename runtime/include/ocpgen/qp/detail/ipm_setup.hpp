#pragma once
// RiccatiIpm: the data checks, loading the inequalities and the cold or warm start.
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "ocpgen/linalg/all_finite.hpp"
#include "ocpgen/qp/riccati_ipm_class.hpp"

namespace ocpgen::qp {

namespace detail {
template <class V>
bool indices_in(const V& idx, int n) noexcept {
  for (int i = 0; i < idx.size(); ++i)
    if (idx(i) < 0 || idx(i) >= n) return false;
  return true;
}
}  // namespace detail

// Bounds may be infinite but never NaN; everything else must be finite.
template <Dims dm>
bool RiccatiIpm<dm>::data_finite(const OcpQp<dm>& qp) noexcept {
  bool ok = true;
  for_each_field(qp, [&ok](const FieldTag& tag, const auto& v) {
    if constexpr (std::is_floating_point_v<typename std::decay_t<decltype(v)>::Scalar>) {
      if (tag.role == FieldRole::data) ok = ok && linalg::all_finite(v);
      if (tag.role == FieldRole::bound) ok = ok && linalg::no_nan(v);
    }
  });
  return ok;
}

template <Dims dm>
void RiccatiIpm<dm>::make_safe(const OcpQp<dm>& qp, OcpQpSolution<dm>& sol) noexcept {
  bool finite = linalg::all_finite(sol.pi[0]);
  for (int k = 0; k <= N; ++k) finite = finite && linalg::all_finite(sol.x[k]);
  for (int k = 0; k < N; ++k)
    finite = finite && linalg::all_finite(sol.u[k]) && linalg::all_finite(sol.pi[k]);
  if (finite && std::isfinite(sol.objective)) return;
  for_each_field(sol, [](const FieldTag&, auto& v) { v.setZero(); });
  if (linalg::all_finite(qp.x0))
    for (auto& x : sol.x) x = qp.x0;
  sol.objective = 0.0;
}

// Every solve starts from zeroed workspace: a failed call (inf or NaN in a step, a stale second-order
// term) must leave nothing that the next call could read.
template <Dims dm>
void RiccatiIpm<dm>::clear_workspace() noexcept {
  for (auto* a : {&x_, &p_, &dx_}) for (auto& v : *a) v.setZero();
  for (auto* a : {&pi_, &e_, &pi_new_}) for (auto& v : *a) v.setZero();
  for (auto* a : {&u_, &kff_, &du_}) for (auto& v : *a) v.setZero();
  for (auto& v : f0_) v.setZero();
  f0N_.setZero();
  for (auto& m : Pnext_) m.lower.setZero();
  Pw_.setZero();
  for (auto& v : Pe_) v.setZero();
  for (auto& m : Kt_) m.setZero();
  for (auto& m : Lr_) m.setIdentity();
  for (auto& in : ineq_) in.clear_workspace();
  ineqN_.clear_workspace();
  sigma_mu_ = 0.0;
  corrector_ = false;
}

template <Dims dm>
bool RiccatiIpm<dm>::load(const OcpQp<dm>& qp) noexcept {
  bool consistent = true;
  for (int k = 0; k < N; ++k) {
    consistent = consistent && (k == 0 || detail::indices_in(qp.idxbx[k], nx)) &&
                 detail::indices_in(qp.idxbu[k], nu) && detail::indices_in(qp.idxs[k], dm.ng);
    if (!consistent) return false;
    consistent = ineq_[k].load(stage_bounds(qp, k), k == 0 ? dm.nbx : 0, dm.nbx + dm.nbu, qp.idxs[k]) &&
                 consistent;
  }
  if (!detail::indices_in(qp.idxbx[N], nx) || !detail::indices_in(qp.idxsN, dm.ngN)) return false;
  consistent = ineqN_.load(terminal_bounds(qp), 0, dm.nbx, qp.idxsN) && consistent;
  n_ineq_ = ineqN_.count();
  for (int k = 0; k < N; ++k) n_ineq_ += ineq_[k].count();
  data_size_ = std::max({Scalar(1), qp.x0.cwiseAbs().maxCoeff(), ineqN_.bound_max(terminal_bounds(qp))});
  for (int k = 0; k < N; ++k)
    data_size_ = std::max({data_size_, qp.b[k].cwiseAbs().maxCoeff(), ineq_[k].bound_max(stage_bounds(qp, k))});
  return consistent;
}

template <Dims dm>
scalar_of<dm> RiccatiIpm<dm>::linear_cost_scale(const OcpQp<dm>& qp) const noexcept {
  // slack weights of absent sides (infinite bound) are left out: no multiplier ever sees them
  Scalar s = qp.q[N].cwiseAbs().maxCoeff();
  if constexpr (dm.nsN > 0)
    s = std::max({s, ineqN_.msl().cwiseProduct(qp.zlN).cwiseAbs().maxCoeff(),
                  ineqN_.msu().cwiseProduct(qp.zuN).cwiseAbs().maxCoeff()});
  for (int k = 0; k < N; ++k) {
    s = std::max(s, qp.r[k].cwiseAbs().maxCoeff());
    if (k > 0) s = std::max(s, qp.q[k].cwiseAbs().maxCoeff());  // q_0 multiplies the fixed x0
    if constexpr (dm.ns > 0)
      s = std::max({s, ineq_[k].msl().cwiseProduct(qp.zl[k]).cwiseAbs().maxCoeff(),
                    ineq_[k].msu().cwiseProduct(qp.zu[k]).cwiseAbs().maxCoeff()});
  }
  return s;
}



template <Dims dm>
void RiccatiIpm<dm>::start(const OcpQp<dm>& qp, const OcpQpSolution<dm>& sol) noexcept {
  x_[0] = qp.x0;
  if (options_.warm_start) {
    for (int k = 1; k <= N; ++k) x_[k] = sol.x[k];
    for (int k = 0; k < N; ++k) {
      u_[k] = sol.u[k];
      pi_[k] = sol.pi[k];
    }
    const Scalar f = options_.warm_start_floor;
    for (int k = 0; k < N; ++k) {
      VecC lam_l, lam_u;
      lam_l << sol.lam_lbx[k], sol.lam_lbu[k], sol.lam_lg[k];
      lam_u << sol.lam_ubx[k], sol.lam_ubu[k], sol.lam_ug[k];
      ineq_[k].warm_start(stage_rows(qp, k, x_[k], u_[k]), stage_bounds(qp, k), lam_l, lam_u, sol.sl[k], sol.su[k],
                          sol.lam_sl[k], sol.lam_su[k], f);
    }
    VecCN lam_l, lam_u;
    lam_l << sol.lam_lbx[N], sol.lam_lgN;
    lam_u << sol.lam_ubx[N], sol.lam_ugN;
    ineqN_.warm_start(terminal_rows(qp, x_[N]), terminal_bounds(qp), lam_l, lam_u, sol.slN, sol.suN, sol.lam_slN,
                      sol.lam_suN, f);
    return;
  }
  for (int k = 1; k <= N; ++k) x_[k].setZero();
  const Scalar mu0 =
      options_.scale_mu0 ? std::max(Scalar(options_.mu0), linear_cost_scale(qp)) : Scalar(options_.mu0);
  for (int k = 0; k < N; ++k) {
    u_[k].setZero();
    pi_[k].setZero();
    ineq_[k].cold_start(stage_rows(qp, k, x_[k], u_[k]), stage_bounds(qp, k), mu0);
  }
  ineqN_.cold_start(terminal_rows(qp, x_[N]), terminal_bounds(qp), mu0);
}

}  // namespace ocpgen::qp
