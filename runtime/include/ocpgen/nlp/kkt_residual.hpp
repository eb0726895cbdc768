#pragma once
// The first-order optimality conditions of the multiple-shooting NLP at a linearisation point. In
// the step formulation the NLP's KKT conditions at the iterate are the QP's KKT conditions at the
// zero step (the Hessian term vanishes), evaluated with the iterate's multipliers and slacks, plus
// the initial-value embedding x0 = x_0; qp/ocp_qp.hpp gives the Lagrangian and its signs.
#include <algorithm>
#include <cmath>
#include <limits>

#include "ocpgen/nlp/evaluation.hpp"
#include "ocpgen/qp/ocp_qp.hpp"

namespace ocpgen::nlp {

namespace detail {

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
  double max() const noexcept { return std::max({stationarity, equality, inequality, complementarity}); }

  // Path rows at the zero step, soft rows relaxed by their slacks.
  template <class V, class Idx, class S>
  void rows(const V& lg, const V& ug, const V& lam_lg, const V& lam_ug, const Idx& idxs, const S& sl, const S& su,
            const S& lam_sl, const S& lam_su, const S& Zl, const S& Zu, const S& zl, const S& zu) noexcept {
    constexpr double inf = std::numeric_limits<double>::infinity();
    for (int i = 0; i < lg.size(); ++i) {
      const int j = soft_slot(idxs, i);
      const double sli = j >= 0 ? sl(j) : 0.0, sui = j >= 0 ? su(j) : 0.0;
      row(lg(i) - sli, ug(i) + sui, lam_lg(i), lam_ug(i));
      if (j < 0) continue;
      // A side with an infinite bound has no slack (qp/ocp_qp.hpp), hence no condition.
      if (std::isfinite(lg(i))) raise(stationarity, Zl(j) * sli + zl(j) - lam_lg(i) - lam_sl(j));
      if (std::isfinite(ug(i))) raise(stationarity, Zu(j) * sui + zu(j) - lam_ug(i) - lam_su(j));
      row(-sli, inf, lam_sl(j), 0.0);  // sl >= 0
      row(-sui, inf, lam_su(j), 0.0);  // su >= 0
    }
  }
};

// Stationarity in u_k, k < N, and x_k, k = 1..N (x_0 is fixed by the embedding).
template <class Qp, class Sol>
void add_stationarity(KktParts& kkt, const Qp& q, const Sol& d) noexcept {
  constexpr auto dm = Qp::dims;
  for (int k = 0; k < dm.N; ++k) {
    qp::Vec<dm.nu> gu =
        q.r[k] + q.B[k].transpose() * d.pi[k] + q.D[k].transpose() * (d.lam_ug[k] - d.lam_lg[k]);
    for (int i = 0; i < dm.nbu; ++i) gu(q.idxbu[k](i)) += d.lam_ubu[k](i) - d.lam_lbu[k](i);
    for (int i = 0; i < dm.nu; ++i) kkt.raise(kkt.stationarity, gu(i));
  }
  for (int k = 1; k <= dm.N; ++k) {
    qp::Vec<dm.nx> gx = q.q[k] - d.pi[k - 1];
    if (k < dm.N) {
      gx += q.A[k].transpose() * d.pi[k] + q.C[k].transpose() * (d.lam_ug[k] - d.lam_lg[k]);
    } else {
      gx += q.CN.transpose() * (d.lam_ugN - d.lam_lgN);
    }
    for (int i = 0; i < dm.nbx; ++i) gx(q.idxbx[k](i)) += d.lam_ubx[k](i) - d.lam_lbx[k](i);
    for (int i = 0; i < dm.nx; ++i) kkt.raise(kkt.stationarity, gx(i));
  }
}

}  // namespace detail

// Max-norm KKT residual of the NLP whose linearisation at the iterate (x_0 its first state) is q,
// with the iterate's multipliers and slacks d, for the measured state x0.
template <class Qp, class Sol>
double kkt_residual(const Qp& q, const Sol& d, const double* x0, const double* x_0) noexcept {
  constexpr auto dm = Qp::dims;
  detail::KktParts kkt;
  for (int i = 0; i < dm.nx; ++i) kkt.raise(kkt.equality, x0[i] - x_0[i]);
  for (int k = 0; k < dm.N; ++k) {
    for (int i = 0; i < dm.nx; ++i) kkt.raise(kkt.equality, q.b[k](i));
  }
  detail::add_stationarity(kkt, q, d);
  for (int k = 0; k < dm.N; ++k) {
    kkt.rows(q.lg[k], q.ug[k], d.lam_lg[k], d.lam_ug[k], q.idxs[k], d.sl[k], d.su[k], d.lam_sl[k], d.lam_su[k],
             q.Zl[k], q.Zu[k], q.zl[k], q.zu[k]);
    for (int i = 0; i < dm.nbu; ++i) kkt.row(q.lbu[k](i), q.ubu[k](i), d.lam_lbu[k](i), d.lam_ubu[k](i));
  }
  kkt.rows(q.lgN, q.ugN, d.lam_lgN, d.lam_ugN, q.idxsN, d.slN, d.suN, d.lam_slN, d.lam_suN, q.ZlN, q.ZuN, q.zlN,
           q.zuN);
  for (int k = 1; k <= dm.N; ++k) {
    for (int i = 0; i < dm.nbx; ++i) kkt.row(q.lbx[k](i), q.ubx[k](i), d.lam_lbx[k](i), d.lam_ubx[k](i));
  }
  return kkt.max();
}

}  // namespace ocpgen::nlp
