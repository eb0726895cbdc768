#pragma once
// Independent check of a primal-dual OcpQpSolution against the sign conventions documented in
// ocp_qp.hpp (test code): returns the worst violation of each KKT condition.
#include <algorithm>

#include "ocpgen/qp/ocp_qp.hpp"

namespace ocpgen::qp::test {

struct KktViolation {
  double stationarity = 0.0, primal = 0.0, complementarity = 0.0, sign = 0.0;
};

namespace detail {
// lam_l * (c - lb + sl) and lam_u * (ub - c + su) for one row (infinite sides skipped).
inline void check_row(KktViolation& v, double c, double lb, double ub, double sl, double su,
                      double lam_l, double lam_u) {
  v.sign = std::max({v.sign, -lam_l, -lam_u, -sl, -su});
  if (std::isfinite(lb)) {
    v.primal = std::max(v.primal, lb - sl - c);
    v.complementarity = std::max(v.complementarity, std::abs(lam_l * (c - lb + sl)));
  } else {
    v.sign = std::max(v.sign, std::abs(lam_l));
  }
  if (std::isfinite(ub)) {
    v.primal = std::max(v.primal, c - ub - su);
    v.complementarity = std::max(v.complementarity, std::abs(lam_u * (ub - c + su)));
  } else {
    v.sign = std::max(v.sign, std::abs(lam_u));
  }
}
template <class V>
double max_abs(const V& v) {
  return v.size() == 0 ? 0.0 : v.cwiseAbs().maxCoeff();
}
}  // namespace detail

namespace detail {
// General rows with their soft slacks (slack j belongs to row idxs(j)); adds C'(lam_u - lam_l).
template <class Cx, class Lg, class Idx, class Sl, class Lam>
void check_general_rows(KktViolation& v, const Eigen::VectorXd& c, const Lg& lg, const Lg& ug,
                        const Idx& idxs, const Sl& sl, const Sl& su, const Lam& lam_l,
                        const Lam& lam_u, const Sl& lam_sl, const Sl& lam_su, const Sl& Zl,
                        const Sl& Zu, const Sl& zl, const Sl& zu, const Cx& C,
                        Eigen::VectorXd& grad) {
  Eigen::VectorXd row_sl = Eigen::VectorXd::Zero(c.size()), row_su = row_sl;
  for (int j = 0; j < idxs.size(); ++j) {
    row_sl(idxs(j)) = sl(j);
    row_su(idxs(j)) = su(j);
    // a slack of an absent side is fixed at 0 and has no stationarity condition
    if (std::isfinite(lg(idxs(j))))
      v.stationarity = std::max(v.stationarity,
                                std::abs(Zl(j) * sl(j) + zl(j) - lam_l(idxs(j)) - lam_sl(j)));
    if (std::isfinite(ug(idxs(j))))
      v.stationarity = std::max(v.stationarity,
                                std::abs(Zu(j) * su(j) + zu(j) - lam_u(idxs(j)) - lam_su(j)));
    v.sign = std::max({v.sign, -lam_sl(j), -lam_su(j)});
    v.complementarity = std::max({v.complementarity, std::abs(sl(j) * lam_sl(j)),
                                  std::abs(su(j) * lam_su(j))});
  }
  for (int i = 0; i < c.size(); ++i)
    check_row(v, c(i), lg(i), ug(i), row_sl(i), row_su(i), lam_l(i), lam_u(i));
  grad += Eigen::MatrixXd(C).transpose() * Eigen::VectorXd(lam_u - lam_l);
}
}  // namespace detail

template <Dims dm>
KktViolation kkt_violation(const OcpQp<dm>& qp, const OcpQpSolution<dm>& s) {
  KktViolation v;
  v.primal = detail::max_abs(s.x[0] - qp.x0);
  for (int k = 0; k < dm.N; ++k) {
    v.primal = std::max(v.primal, detail::max_abs(qp.A[k] * s.x[k] + qp.B[k] * s.u[k] + qp.b[k] -
                                                  s.x[k + 1]));
    Eigen::VectorXd gx = qp.Q[k] * s.x[k] + qp.S[k].transpose() * s.u[k] + qp.q[k] +
                         qp.A[k].transpose() * s.pi[k];
    Eigen::VectorXd gu = qp.R[k] * s.u[k] + qp.S[k] * s.x[k] + qp.r[k] + qp.B[k].transpose() * s.pi[k];
    if (k > 0) gx -= s.pi[k - 1];
    for (int i = 0; k > 0 && i < dm.nbx; ++i) {
      const int j = qp.idxbx[k](i);
      gx(j) += s.lam_ubx[k](i) - s.lam_lbx[k](i);
      detail::check_row(v, s.x[k](j), qp.lbx[k](i), qp.ubx[k](i), 0, 0, s.lam_lbx[k](i),
                        s.lam_ubx[k](i));
    }
    for (int i = 0; i < dm.nbu; ++i) {
      const int j = qp.idxbu[k](i);
      gu(j) += s.lam_ubu[k](i) - s.lam_lbu[k](i);
      detail::check_row(v, s.u[k](j), qp.lbu[k](i), qp.ubu[k](i), 0, 0, s.lam_lbu[k](i),
                        s.lam_ubu[k](i));
    }
    const Eigen::VectorXd c = Eigen::MatrixXd(qp.C[k]) * Eigen::VectorXd(s.x[k]) +
                              Eigen::MatrixXd(qp.D[k]) * Eigen::VectorXd(s.u[k]);
    detail::check_general_rows(v, c, qp.lg[k], qp.ug[k], qp.idxs[k], s.sl[k], s.su[k], s.lam_lg[k],
                               s.lam_ug[k], s.lam_sl[k], s.lam_su[k], qp.Zl[k], qp.Zu[k], qp.zl[k],
                               qp.zu[k], qp.C[k], gx);
    gu += Eigen::MatrixXd(qp.D[k]).transpose() * Eigen::VectorXd(s.lam_ug[k] - s.lam_lg[k]);
    v.stationarity = std::max(v.stationarity, detail::max_abs(gu));
    if (k > 0) v.stationarity = std::max(v.stationarity, detail::max_abs(gx));
  }
  Eigen::VectorXd gx = qp.Q[dm.N] * s.x[dm.N] + qp.q[dm.N] - s.pi[dm.N - 1];
  for (int i = 0; i < dm.nbx; ++i) {
    const int j = qp.idxbx[dm.N](i);
    gx(j) += s.lam_ubx[dm.N](i) - s.lam_lbx[dm.N](i);
    detail::check_row(v, s.x[dm.N](j), qp.lbx[dm.N](i), qp.ubx[dm.N](i), 0, 0, s.lam_lbx[dm.N](i),
                      s.lam_ubx[dm.N](i));
  }
  const Eigen::VectorXd c = Eigen::MatrixXd(qp.CN) * Eigen::VectorXd(s.x[dm.N]);
  detail::check_general_rows(v, c, qp.lgN, qp.ugN, qp.idxsN, s.slN, s.suN, s.lam_lgN, s.lam_ugN,
                             s.lam_slN, s.lam_suN, qp.ZlN, qp.ZuN, qp.zlN, qp.zuN, qp.CN, gx);
  v.stationarity = std::max(v.stationarity, detail::max_abs(gx));
  return v;
}

}  // namespace ocpgen::qp::test
