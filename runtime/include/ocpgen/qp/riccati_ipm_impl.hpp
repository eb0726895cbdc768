#pragma once
// Member definitions of RiccatiIpm (included by riccati_ipm.hpp).
#include <algorithm>
#include <cmath>

#include "ocpgen/qp/riccati_ipm.hpp"

namespace ocpgen::qp {

namespace detail {
// Bounds may be infinite but never NaN; everything else must be finite.
template <class V>
bool no_nan(const V& v) noexcept {
  return !v.hasNaN();
}
// x * 0 is 0 for finite x and NaN for +-inf and NaN: one vectorised sum instead of Eigen's
// allFinite, which tests entry by entry (data_finite reads all the QP data on every solve).
template <class V>
bool finite(const V& v) noexcept {
  return !std::isnan((v.array() * 0.0).sum());
}
template <class V>
bool indices_in(const V& idx, int n) noexcept {
  for (int i = 0; i < idx.size(); ++i)
    if (idx(i) < 0 || idx(i) >= n) return false;
  return true;
}
}  // namespace detail

template <Dims dm>
bool RiccatiIpm<dm>::data_finite(const OcpQp<dm>& qp) noexcept {
  using detail::finite;
  using detail::no_nan;
  bool ok = finite(qp.x0) && finite(qp.Q[N]) && finite(qp.q[N]) && finite(qp.CN) &&
            no_nan(qp.lgN) && no_nan(qp.ugN) && finite(qp.ZlN) && finite(qp.ZuN) &&
            finite(qp.zlN) && finite(qp.zuN);
  for (int k = 0; k < N; ++k)
    ok = ok && finite(qp.A[k]) && finite(qp.B[k]) && finite(qp.b[k]) && finite(qp.Q[k]) &&
         finite(qp.S[k]) && finite(qp.R[k]) && finite(qp.q[k]) && finite(qp.r[k]) &&
         no_nan(qp.lbu[k]) && no_nan(qp.ubu[k]) && finite(qp.C[k]) && finite(qp.D[k]) &&
         no_nan(qp.lg[k]) && no_nan(qp.ug[k]) && finite(qp.Zl[k]) && finite(qp.Zu[k]) &&
         finite(qp.zl[k]) && finite(qp.zu[k]);
  for (int k = 1; k <= N; ++k)
    ok = ok && no_nan(qp.lbx[k]) && no_nan(qp.ubx[k]);
  return ok;
}

template <Dims dm>
void RiccatiIpm<dm>::make_safe(const OcpQp<dm>& qp, OcpQpSolution<dm>& sol) noexcept {
  bool finite = sol.pi[0].allFinite();
  for (int k = 0; k <= N; ++k) finite = finite && sol.x[k].allFinite();
  for (int k = 0; k < N; ++k) finite = finite && sol.u[k].allFinite() && sol.pi[k].allFinite();
  if (finite && std::isfinite(sol.objective)) return;
  const VecX x0 = qp.x0.allFinite() ? VecX(qp.x0) : VecX(VecX::Zero());
  for (int k = 0; k <= N; ++k) {
    sol.x[k] = x0;
    sol.lam_lbx[k].setZero();
    sol.lam_ubx[k].setZero();
  }
  for (int k = 0; k < N; ++k) {
    sol.u[k].setZero();
    sol.pi[k].setZero();
    sol.lam_lbu[k].setZero();
    sol.lam_ubu[k].setZero();
    sol.lam_lg[k].setZero();
    sol.lam_ug[k].setZero();
    sol.sl[k].setZero();
    sol.su[k].setZero();
    sol.lam_sl[k].setZero();
    sol.lam_su[k].setZero();
  }
  sol.lam_lgN.setZero();
  sol.lam_ugN.setZero();
  sol.slN.setZero();
  sol.suN.setZero();
  sol.lam_slN.setZero();
  sol.lam_suN.setZero();
  sol.objective = 0.0;
}

// Every solve starts from zeroed workspace: a failed call (inf or NaN in a step, a stale second-order
// term) must leave nothing that the next call could read.
template <Dims dm>
void RiccatiIpm<dm>::clear_workspace() noexcept {
  for (auto* a : {&x_, &p_, &dx_}) for (auto& v : *a) v.setZero();
  for (auto* a : {&pi_, &e_, &pi_new_}) for (auto& v : *a) v.setZero();
  for (auto* a : {&u_, &kff_, &du_}) for (auto& v : *a) v.setZero();
  for (auto* a : {&f0_, &g_}) for (auto& v : *a) v.setZero();
  f0N_.setZero();
  gN_.setZero();
  for (auto& m : P_) m.setZero();
  for (auto& m : Kt_) m.setZero();
  for (auto& m : Lr_) m.setIdentity();
  for (auto& in : ineq_) in.clear_workspace();
  ineqN_.clear_workspace();
}

template <Dims dm>
bool RiccatiIpm<dm>::load(const OcpQp<dm>& qp) noexcept {
  bool consistent = true;
  for (int k = 0; k < N; ++k) {
    VecC lower, upper, present = VecC::Ones();
    lower << qp.lbx[k], qp.lbu[k], qp.lg[k];
    upper << qp.ubx[k], qp.ubu[k], qp.ug[k];
    if (k == 0) present.template head<dm.nbx>().setZero();
    consistent = consistent && (k == 0 || detail::indices_in(qp.idxbx[k], nx)) &&
                 detail::indices_in(qp.idxbu[k], nu) && detail::indices_in(qp.idxs[k], dm.ng);
    if (!consistent) return false;
    consistent = ineq_[k].load(lower, upper, present, dm.nbx + dm.nbu, qp.idxs[k], qp.Zl[k],
                               qp.Zu[k], qp.zl[k], qp.zu[k]) &&
                 consistent;
  }
  VecCN lower, upper;
  lower << qp.lbx[N], qp.lgN;
  upper << qp.ubx[N], qp.ugN;
  if (!detail::indices_in(qp.idxbx[N], nx) || !detail::indices_in(qp.idxsN, dm.ngN)) return false;
  consistent = ineqN_.load(lower, upper, VecCN::Ones(), dm.nbx, qp.idxsN, qp.ZlN, qp.ZuN, qp.zlN,
                           qp.zuN) &&
               consistent;
  n_ineq_ = ineqN_.count();
  for (int k = 0; k < N; ++k) n_ineq_ += ineq_[k].count();
  data_size_ = std::max({1.0, qp.x0.cwiseAbs().maxCoeff(), ineqN_.bound_max()});
  for (int k = 0; k < N; ++k)
    data_size_ = std::max({data_size_, qp.b[k].cwiseAbs().maxCoeff(), ineq_[k].bound_max()});
  return consistent;
}

template <Dims dm>
double RiccatiIpm<dm>::linear_cost_scale(const OcpQp<dm>& qp) const noexcept {
  // slack weights of absent sides (infinite bound) are left out: no multiplier ever sees them
  double s = qp.q[N].cwiseAbs().maxCoeff();
  if constexpr (dm.nsN > 0)
    s = std::max({s, ineqN_.msl.cwiseProduct(qp.zlN).cwiseAbs().maxCoeff(),
                  ineqN_.msu.cwiseProduct(qp.zuN).cwiseAbs().maxCoeff()});
  for (int k = 0; k < N; ++k) {
    s = std::max(s, qp.r[k].cwiseAbs().maxCoeff());
    if (k > 0) s = std::max(s, qp.q[k].cwiseAbs().maxCoeff());  // q_0 multiplies the fixed x0
    if constexpr (dm.ns > 0)
      s = std::max({s, ineq_[k].msl.cwiseProduct(qp.zl[k]).cwiseAbs().maxCoeff(),
                    ineq_[k].msu.cwiseProduct(qp.zu[k]).cwiseAbs().maxCoeff()});
  }
  return s;
}

// [B A; D C] [u; x]: the dynamics rows, then the general rows of stage k, from the QP's blocks
// column by column (each entry sums over u, then x)
template <Dims dm>
auto RiccatiIpm<dm>::stage_product(const OcpQp<dm>& qp, int k, const VecU& u,
                                   const VecX& x) noexcept -> VecJ {
  VecJ Jz = VecJ::Zero();
  auto dyn = Jz.template head<nx>();
  for (int l = 0; l < nu; ++l) dyn += qp.B[k].col(l) * u(l);
  for (int l = 0; l < nx; ++l) dyn += qp.A[k].col(l) * x(l);
  if constexpr (dm.ng > 0) {
    auto gen = Jz.template tail<dm.ng>();
    for (int l = 0; l < nu; ++l) gen += qp.D[k].col(l) * u(l);
    for (int l = 0; l < nx; ++l) gen += qp.C[k].col(l) * x(l);
  }
  return Jz;
}

template <Dims dm>
void RiccatiIpm<dm>::jacobian_transposed(const OcpQp<dm>& qp, int k, const double* y_dyn,
                                         const double* y_g, Vec<nzp>& out) noexcept {
  kernel::gemv_transposed<nx, nu, nx, false>(qp.B[k].data(), y_dyn, out.data());
  kernel::gemv_transposed<nx, nx, nx, false>(qp.A[k].data(), y_dyn, out.data() + xo);
  if constexpr (dm.ng > 0) {
    if (y_g == nullptr) return;
    kernel::gemv_transposed<dm.ng, nu, dm.ng, true>(qp.D[k].data(), y_g, out.data());
    kernel::gemv_transposed<dm.ng, nx, dm.ng, true>(qp.C[k].data(), y_g, out.data() + xo);
  }
}

// The stacked rows [x[idxbx]; u[idxbu]; C x + D u] of stage k, given Jz = stage_product(k, u, x).
template <Dims dm>
typename RiccatiIpm<dm>::VecC RiccatiIpm<dm>::stage_rows(const OcpQp<dm>& qp, int k,
                                                         const VecX& x, const VecU& u,
                                                         const VecJ& Jz) const noexcept {
  VecC c;
  for (int i = 0; i < dm.nbx; ++i) c(i) = x(qp.idxbx[k](i));
  for (int i = 0; i < dm.nbu; ++i) c(dm.nbx + i) = u(qp.idxbu[k](i));
  if constexpr (dm.ng > 0) c.template tail<dm.ng>() = Jz.template segment<dm.ng>(nx);
  return c;
}

template <Dims dm>
typename RiccatiIpm<dm>::VecC RiccatiIpm<dm>::stage_rows(const OcpQp<dm>& qp, int k,
                                                         const VecX& x,
                                                         const VecU& u) const noexcept {
  return stage_rows(qp, k, x, u, stage_product(qp, k, u, x));
}

template <Dims dm>
typename RiccatiIpm<dm>::VecCN RiccatiIpm<dm>::terminal_rows(const OcpQp<dm>& qp,
                                                             const VecX& x) const noexcept {
  VecCN c;
  for (int i = 0; i < dm.nbx; ++i) c(i) = x(qp.idxbx[N](i));
  if constexpr (dm.ngN > 0) c.template tail<dm.ngN>().noalias() = qp.CN * x;
  return c;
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
    const double f = options_.warm_start_floor;
    for (int k = 0; k < N; ++k) {
      VecC lam_l, lam_u;
      lam_l << sol.lam_lbx[k], sol.lam_lbu[k], sol.lam_lg[k];
      lam_u << sol.lam_ubx[k], sol.lam_ubu[k], sol.lam_ug[k];
      ineq_[k].warm_start(stage_rows(qp, k, x_[k], u_[k]), lam_l, lam_u, sol.sl[k], sol.su[k],
                          sol.lam_sl[k], sol.lam_su[k], f);
    }
    VecCN lam_l, lam_u;
    lam_l << sol.lam_lbx[N], sol.lam_lgN;
    lam_u << sol.lam_ubx[N], sol.lam_ugN;
    ineqN_.warm_start(terminal_rows(qp, x_[N]), lam_l, lam_u, sol.slN, sol.suN, sol.lam_slN,
                      sol.lam_suN, f);
    return;
  }
  for (int k = 1; k <= N; ++k) x_[k].setZero();
  const double mu0 =
      options_.scale_mu0 ? std::max(options_.mu0, linear_cost_scale(qp)) : options_.mu0;
  for (int k = 0; k < N; ++k) {
    u_[k].setZero();
    pi_[k].setZero();
    ineq_[k].cold_start(stage_rows(qp, k, x_[k], u_[k]), mu0);
  }
  ineqN_.cold_start(terminal_rows(qp, x_[N]), mu0);
}

template <Dims dm>
void RiccatiIpm<dm>::evaluate_residuals(const OcpQp<dm>& qp) noexcept {
  double stat = 0.0, eq = 0.0, ineq = 0.0, comp = 0.0, ray_residual = 0.0;
  for (int k = 0; k < N; ++k) {
    const VecJ Jz = stage_product(qp, k, u_[k], x_[k]);
    ineq_[k].residuals(stage_rows(qp, k, x_[k], u_[k], Jz));
    e_[k] = x_[k + 1] - qp.b[k] - Jz.template head<nx>();
    stage_cost_gradient(qp, k);
    eq = std::max(eq, e_[k].cwiseAbs().maxCoeff());
    ineq = std::max(ineq, ineq_[k].primal_residual_max());
    comp = std::max(comp, ineq_[k].complementarity_max());
    stat = std::max(stat, ineq_[k].slack_stationarity_max());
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
  ineqN_.residuals(terminal_rows(qp, x_[N]));
  ineq = std::max(ineq, ineqN_.primal_residual_max());
  comp = std::max(comp, ineqN_.complementarity_max());
  stat = std::max(stat, ineqN_.slack_stationarity_max());
  {
    const VecCN dual = ineqN_.lamu - ineqN_.laml;
    f0N_.noalias() = qp.Q[N] * x_[N];
    f0N_ += qp.q[N];
    VecX rx = -pi_[N - 1];
    if constexpr (dm.ngN > 0) rx.noalias() += qp.CN.transpose() * dual.template tail<dm.ngN>();
    for (int i = 0; i < dm.nbx; ++i) rx(qp.idxbx[N](i)) += dual(i);
    ray_residual += rx.cwiseAbs().sum();
    rx += f0N_;
    stat = std::max(stat, rx.cwiseAbs().maxCoeff());
  }
  double comp_sum = ineqN_.complementarity_sum();
  for (int k = 0; k < N; ++k) comp_sum += ineq_[k].complementarity_sum();
  // Ipopt's dual scaling s_d = max(100, mean |multiplier|) / 100 (Waechter & Biegler 2006, eq. 5)
  double dual_sum = ineqN_.dual_sum();
  for (int k = 0; k < N; ++k) dual_sum += pi_[k].cwiseAbs().sum() + ineq_[k].dual_sum();
  ray_residual_ = ray_residual;
  stats_.res_stat = stat;
  stats_.stat_scale = std::max(1.0, dual_sum / (N * nx + n_ineq_) / 100.0);
  stats_.res_eq = eq;
  stats_.res_ineq = ineq;
  stats_.res_comp = comp;
  stats_.mu = n_ineq_ > 0.0 ? comp_sum / n_ineq_ : 0.0;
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
  if (!(options_.infeasibility_radius > 0.0)) return false;
  double ray = ineqN_.ray_value() + pi_[0].dot(qp.A[0] * qp.x0);
  double residual = ray_residual_ + ineqN_.slack_ray_residual();
  double size = std::max({data_size_, x_[N].cwiseAbs().maxCoeff(), ineqN_.slack_max()});
  if constexpr (dm.ng > 0) {
    const auto& in = ineq_[0];
    const VecC dual = in.mu.cwiseProduct(in.lamu) - in.ml.cwiseProduct(in.laml);
    ray += dual.template tail<dm.ng>().dot(qp.C[0] * qp.x0);
  }
  for (int k = 0; k < N; ++k) {
    ray += pi_[k].dot(qp.b[k]) + ineq_[k].ray_value();
    residual += ineq_[k].slack_ray_residual();
    size = std::max({size, x_[k].cwiseAbs().maxCoeff(), u_[k].cwiseAbs().maxCoeff(),
                     ineq_[k].slack_max()});
  }
  return ray > 0.0 && ray > options_.infeasibility_radius * size * residual;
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
  for (int l = 0; l < nx; ++l) {
    fu += qp.S[k].col(l) * x_[k](l);
    fx += qp.Q[k].col(l) * x_[k](l);
  }
  f0_[k].template head<nu>() = fu + qp.r[k];
  f0_[k].template tail<nx>() = fx + qp.q[k];
}

// Cost gradient (f0, from evaluate_residuals) plus J' gamma (gamma from the latest linearise),
// without the dynamics multipliers.
template <Dims dm>
void RiccatiIpm<dm>::build_gradients(const OcpQp<dm>& qp) noexcept {
  for (int k = 0; k < N; ++k) {
    const VecC& g = ineq_[k].gamma;
    g_[k] = f0_[k];
    if constexpr (dm.ng > 0) {
      VecU ju;
      VecX jx;
      kernel::gemv_transposed<dm.ng, nu, dm.ng, false>(qp.D[k].data(), g.data() + dm.nbx + dm.nbu,
                                                       ju.data());
      kernel::gemv_transposed<dm.ng, nx, dm.ng, false>(qp.C[k].data(), g.data() + dm.nbx + dm.nbu,
                                                       jx.data());
      g_[k].template head<nu>() += ju;
      g_[k].template tail<nx>() += jx;
    }
    for (int i = 0; i < dm.nbu; ++i) g_[k](qp.idxbu[k](i)) += g(dm.nbx + i);
    if (k == 0) continue;
    for (int i = 0; i < dm.nbx; ++i) g_[k](nu + qp.idxbx[k](i)) += g(i);
  }
  const VecCN& g = ineqN_.gamma;
  gN_ = f0N_;
  if constexpr (dm.ngN > 0) gN_.noalias() += qp.CN.transpose() * g.template tail<dm.ngN>();
  for (int i = 0; i < dm.nbx; ++i) gN_(qp.idxbx[N](i)) += g(i);
}

// Barrier weights of the boxes of stage k added to the diagonal of its stacked Hessian (no
// selection matrices).
template <Dims dm>
void RiccatiIpm<dm>::add_box_weights(const OcpQp<dm>& qp, int k, Mat<nzp, nz>& H) const noexcept {
  const auto& w = ineq_[k].w;
  for (int i = 0; i < dm.nbu; ++i) H(qp.idxbu[k](i), qp.idxbu[k](i)) += w(dm.nbx + i);
  if (k == 0) return;
  for (int i = 0; i < dm.nbx; ++i) H(xo + qp.idxbx[k](i), nu + qp.idxbx[k](i)) += w(i);
}

// Stage k's data in the layout of nzp: Jt_ = [B A; D C]' and H_ = [R S; S' Q] (their zero rows
// stay zero).
template <Dims dm>
void RiccatiIpm<dm>::load_stage(const OcpQp<dm>& qp, int k) noexcept {
  Jt_.template topLeftCorner<nu, nx>() = qp.B[k].transpose();
  Jt_.template block<nx, nx>(xo, 0) = qp.A[k].transpose();
  if constexpr (dm.ng > 0) {
    Jt_.template block<nu, dm.ng>(0, nx) = qp.D[k].transpose();
    Jt_.template block<nx, dm.ng>(xo, nx) = qp.C[k].transpose();
  }
  H_.template topRows<nu>() << qp.R[k], qp.S[k];
  H_.template block<nx, nu>(xo, 0) = qp.S[k].transpose();
  H_.template block<nx, nx>(xo, nu) = qp.Q[k];
}

// Backward Riccati factorisation of the condensed Newton matrix (depends on the weights w only):
// H = [R S; S' Q] + [B A]' P [B A] + [D C]' diag(w) [D C] + box weights (lower triangle only),
// the two products as one, Jt [P [B A]; diag(w) [D C]]; K = -H_uu^{-1} H_xu', P = H_xx + H_xu K,
// mirrored to full storage for the next product.
template <Dims dm>
bool RiccatiIpm<dm>::factorise(const OcpQp<dm>& qp) noexcept {
  {
    const auto& w = ineqN_.w;
    auto P = P_[N].template topRows<nx>();
    P = qp.Q[N];
    if constexpr (dm.ngN > 0) {
      const Mat<dm.ngN, nx> WC = w.template tail<dm.ngN>().asDiagonal() * qp.CN;
      // lazy: the general product's packing set-up costs more than the 22 x 7 x 22 arithmetic
      P.noalias() += qp.CN.transpose().lazyProduct(WC);
    }
    for (int i = 0; i < dm.nbx; ++i) P(qp.idxbx[N](i), qp.idxbx[N](i)) += w(i);
  }
  static_assert(xo + nxp == nzp, "H_xu and H_xx are read with nxp rows from row xo");
  // rows 0..nx-1: P_{k+1} [B A] (written with nxp rows: the padding rows of P are zero, and the
  // rows beyond nx are overwritten by diag(w) [D C] next); [B A] is read transposed from Jt, its
  // B and A read in place
  auto& PBA_WDC = PBA_WDC_;
  auto& H = H_;
  // their zero rows stay zero (a NaN from a failed solve must not survive in them)
  H.setZero();
  Jt_.setZero();
  for (int k = N - 1; k >= 0; --k) {
    kernel::gemm<nxp, nx, nu, nxp, nx, nxg, false, false, false>(P_[k + 1].data(),
                                                                 qp.B[k].data(), PBA_WDC.data());
    kernel::gemm<nxp, nx, nx, nxp, nx, nxg, false, false, false>(
        P_[k + 1].data(), qp.A[k].data(), PBA_WDC.data() + nxg * nu);
    if constexpr (dm.ng > 0) {
      const auto wg = ineq_[k].w.template tail<dm.ng>();
      for (int j = 0; j < nu; ++j)
        PBA_WDC.col(j).template segment<dm.ng>(nx) = wg.cwiseProduct(qp.D[k].col(j));
      for (int j = 0; j < nx; ++j)
        PBA_WDC.col(nu + j).template segment<dm.ng>(nx) = wg.cwiseProduct(qp.C[k].col(j));
    }
    // the u columns whole, the x columns as a lower triangle from row xo, onto [R S; S' Q]
    load_stage(qp, k);
    kernel::gemm<nzp, nj, nu, nzp, nxg, nzp, false, false, true, nzp>(
        Jt_.data(), PBA_WDC.data(), H.data(), H.data());
    kernel::gemm<nxp, nj, nx, nzp, nxg, nzp, true, false, true, nzp>(
        Jt_.data() + xo, PBA_WDC.data() + nxg * nu, H.data() + xo + nzp * nu,
        H.data() + xo + nzp * nu);
    add_box_weights(qp, k, H);
    const double shift = kernel::cholesky_shifted<nu>(H.template topLeftCorner<nu, nu>(), Lr_[k]);
    if (shift < 0.0) return false;
    if (shift > 0.0) ++stats_.shifted_factorisations;
    // K' = -H_xu H_uu^{-1}; rows xo .. xo + nxp of H: H_xu, then zero padding
    Kt_[k] = -H.template block<nxp, nu>(xo, 0);
    kernel::cholesky_solve_right(Lr_[k], Kt_[k]);
    if (k == 0) break;
    Mat<nxp, nx>& P = P_[k];
    kernel::gemm<nxp, nu, nx, nzp, nxp, nxp, true, true, true, nzp>(
        H.data() + xo, Kt_[k].data(), H.data() + xo + nzp * nu, P.data());
    for (int j = 1; j < nx; ++j)
      for (int i = 0; i < j; ++i) P(i, j) = P(j, i);
  }
  return true;
}

// Right-hand side sweep and forward pass: the step (dx, du) and the new dynamics multipliers.
template <Dims dm>
void RiccatiIpm<dm>::solve_newton(const OcpQp<dm>& qp) noexcept {
  build_gradients(qp);
  p_[N] = gN_;
  VecX v;
  Vec<nzp> gz;
  for (int k = N - 1; k >= 0; --k) {
    // value-function gradient at dx_{k+1} = A dx + B du - e: P (-e) + p (P is symmetric)
    Vec<nxp> Pe;
    kernel::gemv<nxp, nx, nxp, false>(P_[k + 1].data(), e_[k].data(), Pe.data());
    v = p_[k + 1] - Pe.template head<nx>();
    jacobian_transposed(qp, k, v.data(), nullptr, gz);
    gz.template head<nu>() += g_[k].template head<nu>();
    const VecU rbar = gz.template head<nu>();
    kff_[k] = -rbar;
    kernel::cholesky_solve(Lr_[k], kff_[k]);
    if (k == 0) break;
    Vec<nxp> Kr;  // K' rbar
    kernel::gemv<nxp, nu, nxp, false>(Kt_[k].data(), rbar.data(), Kr.data());
    p_[k] = gz.template segment<nx>(xo) + g_[k].template tail<nx>() + Kr.template head<nx>();
  }
  dx_[0].setZero();
  for (int k = 0; k < N; ++k) {
    du_[k] = kff_[k];
    du_[k].noalias() += Kt_[k].template topRows<nx>().transpose().lazyProduct(dx_[k]);
    // e_ is x_{k+1} - A x - B u - b, so the linearised dynamics give dx_{k+1} = A dx + B du - e
    const VecJ Jdz = stage_product(qp, k, du_[k], dx_[k]);
    dx_[k + 1] = Jdz.template head<nx>() - e_[k];
    ineq_[k].recover(stage_rows(qp, k, dx_[k], du_[k], Jdz));
    Vec<nxp> Pdx;
    kernel::gemv<nxp, nx, nxp, false>(P_[k + 1].data(), dx_[k + 1].data(), Pdx.data());
    pi_new_[k] = p_[k + 1] + Pdx.template head<nx>();
  }
  {
    VecCN dc;
    for (int i = 0; i < dm.nbx; ++i) dc(i) = dx_[N](qp.idxbx[N](i));
    if constexpr (dm.ngN > 0) dc.template tail<dm.ngN>().noalias() = qp.CN * dx_[N];
    ineqN_.recover(dc);
  }
}

template <Dims dm>
double RiccatiIpm<dm>::max_step() const noexcept {
  double a = ineqN_.max_step(1e300);
  for (int k = 0; k < N; ++k) a = ineq_[k].max_step(a);
  return a;
}

template <Dims dm>
double RiccatiIpm<dm>::complementarity_after(double alpha) const noexcept {
  double s = ineqN_.complementarity_after(alpha);
  for (int k = 0; k < N; ++k) s += ineq_[k].complementarity_after(alpha);
  return s;
}

// One sum instead of a test per component: a NaN or inf anywhere makes it non-finite (a sum that
// overflows from finite parts is a step of 1e308, a failure as well).
template <Dims dm>
bool RiccatiIpm<dm>::step_finite() const noexcept {
  double s = ineqN_.step_sum();
  for (int k = 0; k < N; ++k)
    s += ineq_[k].step_sum() + du_[k].sum() + dx_[k + 1].sum() + pi_new_[k].sum();
  return std::isfinite(s);
}

template <Dims dm>
void RiccatiIpm<dm>::take_step(double alpha) noexcept {
  for (int k = 0; k < N; ++k) {
    x_[k + 1] += alpha * dx_[k + 1];
    u_[k] += alpha * du_[k];
    pi_[k] += alpha * (pi_new_[k] - pi_[k]);
    ineq_[k].take_step(alpha);
  }
  ineqN_.take_step(alpha);
}

template <Dims dm>
void RiccatiIpm<dm>::export_solution(const OcpQp<dm>& qp, OcpQpSolution<dm>& sol) const noexcept {
  double obj = 0.0;
  for (int k = 0; k < N; ++k) {
    const auto& in = ineq_[k];
    sol.x[k] = x_[k];
    sol.u[k] = u_[k];
    sol.pi[k] = pi_[k];
    const VecC laml = in.ml.cwiseProduct(in.laml), lamu = in.mu.cwiseProduct(in.lamu);
    sol.lam_lbx[k] = laml.template head<dm.nbx>();
    sol.lam_ubx[k] = lamu.template head<dm.nbx>();
    sol.lam_lbu[k] = laml.template segment<dm.nbu>(dm.nbx);
    sol.lam_ubu[k] = lamu.template segment<dm.nbu>(dm.nbx);
    sol.lam_lg[k] = laml.template tail<dm.ng>();
    sol.lam_ug[k] = lamu.template tail<dm.ng>();
    sol.sl[k] = in.reported_sl();
    sol.su[k] = in.reported_su();
    sol.lam_sl[k] = in.msl.cwiseProduct(in.lamsl);
    sol.lam_su[k] = in.msu.cwiseProduct(in.lamsu);
    obj += 0.5 * x_[k].dot(qp.Q[k] * x_[k]) + u_[k].dot(qp.S[k] * x_[k]) +
           0.5 * u_[k].dot(qp.R[k] * u_[k]) + qp.q[k].dot(x_[k]) + qp.r[k].dot(u_[k]) +
           in.slack_cost();
  }
  sol.x[N] = x_[N];
  const VecCN laml = ineqN_.ml.cwiseProduct(ineqN_.laml), lamu = ineqN_.mu.cwiseProduct(ineqN_.lamu);
  sol.lam_lbx[N] = laml.template head<dm.nbx>();
  sol.lam_ubx[N] = lamu.template head<dm.nbx>();
  sol.lam_lgN = laml.template tail<dm.ngN>();
  sol.lam_ugN = lamu.template tail<dm.ngN>();
  sol.slN = ineqN_.reported_sl();
  sol.suN = ineqN_.reported_su();
  sol.lam_slN = ineqN_.msl.cwiseProduct(ineqN_.lamsl);
  sol.lam_suN = ineqN_.msu.cwiseProduct(ineqN_.lamsu);
  obj += 0.5 * x_[N].dot(qp.Q[N] * x_[N]) + qp.q[N].dot(x_[N]) + ineqN_.slack_cost();
  sol.objective = obj;
}

template <Dims dm>
Status RiccatiIpm<dm>::solve(const OcpQp<dm>& qp, OcpQpSolution<dm>& sol) noexcept {
  stats_ = IpmStats{};
  auto fail = [&](Status s) {
    make_safe(qp, sol);
    stats_.status = s;
    return s;
  };
  clear_workspace();
  if (!data_finite(qp)) return fail(Status::nonfinite_input);
  if (!load(qp)) return fail(Status::infeasible);
  if (options_.warm_start) make_safe(qp, sol);
  start(qp, sol);
  const double tau = options_.fraction_to_boundary;
  Status status = Status::max_iterations;
  for (int it = 0;; ++it) {
    evaluate_residuals(qp);
    stats_.iterations = it;
    if (stats_.res_stat <= options_.tol_stat * stats_.stat_scale && stats_.res_eq <= options_.tol_eq &&
        stats_.res_ineq <= options_.tol_ineq && stats_.res_comp <= options_.tol_comp) {
      status = Status::success;
      break;
    }
    if (infeasibility_certified(qp)) {
      status = Status::infeasible;
      break;
    }
    if (it >= options_.max_iterations) break;
    // predictor (affine scaling) step
    for (auto& in : ineq_) in.linearise(0.0, false);
    ineqN_.linearise(0.0, false);
    if (!factorise(qp)) {
      status = Status::numerical_failure;
      break;
    }
    solve_newton(qp);
    if (!step_finite()) {
      status = Status::numerical_failure;
      break;
    }
    const double mu = stats_.mu;
    const double alpha_aff = std::min(1.0, max_step());
    const double mu_aff = n_ineq_ > 0.0 ? complementarity_after(alpha_aff) / n_ineq_ : 0.0;
    const double ratio = mu > 0.0 ? mu_aff / mu : 0.0;
    // Mehrotra's centring, with a floor: driving mu far below tol_comp only makes lam / t explode
    // (ill-conditioned Riccati factors) while the stationarity residual has nothing left to gain.
    const double sigma_mu =
        std::max(std::clamp(ratio * ratio * ratio, 0.0, 1.0) * mu, 1e-3 * options_.tol_comp);
    // centring-corrector step with the same factorisation
    for (auto& in : ineq_) {
      in.store_second_order_term();
      in.linearise(sigma_mu, true);
    }
    ineqN_.store_second_order_term();
    ineqN_.linearise(sigma_mu, true);
    solve_newton(qp);
    if (!step_finite()) {
      status = Status::numerical_failure;
      break;
    }
    take_step(std::min(1.0, std::max(tau, 1.0 - mu) * max_step()));
    double dual = ineqN_.dual_max();
    for (const auto& in : ineq_) dual = std::max(dual, in.dual_max());
    if (dual > options_.infeasibility_dual_bound) {
      evaluate_residuals(qp);
      stats_.iterations = it + 1;
      status = Status::infeasible;
      break;
    }
  }
  export_solution(qp, sol);
  stats_.status = status;
  return status;
}

}  // namespace ocpgen::qp
