#pragma once
// RtiSolver::kkt_residual: the first-order optimality conditions of the multiple-shooting NLP at
// the last linearisation point. In the step formulation the NLP's KKT conditions at the iterate
// are the QP's KKT conditions at the zero step (the Hessian term vanishes), evaluated with the
// stored multipliers and slacks; qp/ocp_qp.hpp gives the Lagrangian and its signs.
#include <algorithm>
#include <cmath>
#include <limits>

#include "ocpgen/rti.hpp"

namespace ocpgen {

namespace rti_detail {

// Max-norm accumulators of the four KKT parts.
struct KktParts {
  double stationarity = 0.0, equality = 0.0, inequality = 0.0, complementarity = 0.0;
  static void raise(double& part, double v) noexcept {
    part = std::isnan(v) ? std::numeric_limits<double>::infinity() : std::max(part, std::abs(v));
  }
  // A row value 0 (the zero step) against lower <= 0 <= upper with multipliers lam_l, lam_u.
  void row(double lower, double upper, double lam_l, double lam_u) noexcept {
    raise(inequality, std::max({0.0, lower, -upper}));
    if (std::isfinite(lower)) raise(complementarity, lam_l * lower);
    if (std::isfinite(upper)) raise(complementarity, lam_u * upper);
  }
  double max() const noexcept {
    return std::max({stationarity, equality, inequality, complementarity});
  }
};

// Position of row i among the soft rows idxs (std::array or Eigen vector), or -1.
template <class Idx>
int soft_slot(const Idx& idxs, int i) noexcept {
  for (int j = 0; j < static_cast<int>(idxs.size()); ++j) {
    if (idxs[j] == i) return j;
  }
  return -1;
}

}  // namespace rti_detail

template <OcpModel M>
double RtiSolver<M>::kkt_residual(const State& x0) const noexcept {
  if (!prepared_) return std::numeric_limits<double>::infinity();
  const Qp& q = qp_;
  const QpSolution& d = duals_;
  rti_detail::KktParts kkt;
  for (int i = 0; i < nx; ++i) kkt.raise(kkt.equality, x0[i] - x_[0][i]);
  for (int k = 0; k < N; ++k) {
    for (int i = 0; i < nx; ++i) kkt.raise(kkt.equality, q.b[k](i));
  }
  // Stationarity in u_k, k < N, and x_k, k = 1..N (x_0 is fixed by the embedding).
  for (int k = 0; k < N; ++k) {
    qp::Vec<nu> gu =
        q.r[k] + q.B[k].transpose() * d.pi[k] + q.D[k].transpose() * (d.lam_ug[k] - d.lam_lg[k]);
    for (int i = 0; i < M::nbu; ++i) gu(q.idxbu[k](i)) += d.lam_ubu[k](i) - d.lam_lbu[k](i);
    for (int i = 0; i < nu; ++i) kkt.raise(kkt.stationarity, gu(i));
  }
  for (int k = 1; k <= N; ++k) {
    qp::Vec<nx> gx = q.q[k] - d.pi[k - 1];
    if (k < N) {
      gx += q.A[k].transpose() * d.pi[k] + q.C[k].transpose() * (d.lam_ug[k] - d.lam_lg[k]);
    } else {
      gx += q.CN.transpose() * (d.lam_ugN - d.lam_lgN);
    }
    for (int i = 0; i < M::nbx; ++i) gx(q.idxbx[k](i)) += d.lam_ubx[k](i) - d.lam_lbx[k](i);
    for (int i = 0; i < nx; ++i) kkt.raise(kkt.stationarity, gx(i));
  }
  // Inequalities at the zero step, soft rows relaxed by their slacks.
  constexpr double inf = std::numeric_limits<double>::infinity();
  auto rows = [&kkt](const auto& lg, const auto& ug, const auto& lam_lg, const auto& lam_ug,
                     const auto& idxs, const auto& sl, const auto& su, const auto& lam_sl,
                     const auto& lam_su, const auto& Zl, const auto& Zu, const auto& zl,
                     const auto& zu) {
    for (int i = 0; i < lg.size(); ++i) {
      const int j = rti_detail::soft_slot(idxs, i);
      const double sli = j >= 0 ? sl(j) : 0.0, sui = j >= 0 ? su(j) : 0.0;
      kkt.row(lg(i) - sli, ug(i) + sui, lam_lg(i), lam_ug(i));
      if (j < 0) continue;
      // A side with an infinite bound has no slack (qp/ocp_qp.hpp), hence no condition.
      if (std::isfinite(lg(i)))
        kkt.raise(kkt.stationarity, Zl(j) * sli + zl(j) - lam_lg(i) - lam_sl(j));
      if (std::isfinite(ug(i)))
        kkt.raise(kkt.stationarity, Zu(j) * sui + zu(j) - lam_ug(i) - lam_su(j));
      kkt.row(-sli, inf, lam_sl(j), 0.0);  // sl >= 0
      kkt.row(-sui, inf, lam_su(j), 0.0);  // su >= 0
    }
  };
  for (int k = 0; k < N; ++k) {
    rows(q.lg[k], q.ug[k], d.lam_lg[k], d.lam_ug[k], q.idxs[k], d.sl[k], d.su[k], d.lam_sl[k],
         d.lam_su[k], q.Zl[k], q.Zu[k], q.zl[k], q.zu[k]);
    for (int i = 0; i < M::nbu; ++i)
      kkt.row(q.lbu[k](i), q.ubu[k](i), d.lam_lbu[k](i), d.lam_ubu[k](i));
  }
  rows(q.lgN, q.ugN, d.lam_lgN, d.lam_ugN, q.idxsN, d.slN, d.suN, d.lam_slN, d.lam_suN, q.ZlN,
       q.ZuN, q.zlN, q.zuN);
  for (int k = 1; k <= N; ++k) {
    for (int i = 0; i < M::nbx; ++i)
      kkt.row(q.lbx[k](i), q.ubx[k](i), d.lam_lbx[k](i), d.lam_ubx[k](i));
  }
  return kkt.max();
}

}  // namespace ocpgen
