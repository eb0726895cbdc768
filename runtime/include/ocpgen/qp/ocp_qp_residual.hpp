#pragma once
// The KKT residual of an OcpQp at a primal-dual point (HPIPM's ocp_qp_res): max-norms of the four
// groups of first-order conditions, with the Lagrangian and its signs of ocp_qp.hpp.
//   stationarity     the Lagrangian's gradient in u_k (k < N), x_k (k = 1..N; x_0 is fixed) and in
//                    the soft slacks of the sides with a finite bound
//   equality         x_0 - x0 and the dynamics x_{k+1} - A x - B u - b
//   inequality       the violation max(0, lb - sl - c, c - ub - su) of every row, and of sl, su >= 0
//   complementarity  |lam_l (c - lb + sl)|, |lam_u (ub + su - c)| for the finite sides, and
//                    |lam_sl sl|, |lam_su su|
// An infinite bound side has no slack and no condition. A NaN anywhere makes its group infinite.
// This is the public definition used by the NLP layer and the tests; RiccatiIpm keeps its own
// figures on its internal slack form (riccati_ipm.hpp says why).
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ocpgen/qp/ocp_qp.hpp"

namespace ocpgen::qp {

// In double whatever the QP's scalar: a measure for reports and stopping tests.
struct KktResidual {
  double stationarity = 0.0, equality = 0.0, inequality = 0.0, complementarity = 0.0;
  double max() const noexcept {
    return std::max({stationarity, equality, inequality, complementarity});
  }
};

namespace detail {

// Max-norm accumulation in which a NaN counts as an infinite residual.
inline void raise(double& part, double v) noexcept {
  part = std::isnan(v) ? std::numeric_limits<double>::infinity() : std::max(part, std::abs(v));
}
template <class V>
void raise_all(double& part, const V& v) noexcept {
  for (int i = 0; i < v.size(); ++i) raise(part, v(i));
}

// One row: lower = lb - sl - c <= 0 <= upper = ub + su - c, multipliers lam_l, lam_u.
inline void kkt_row(KktResidual& r, double lower, double upper, double lam_l, double lam_u) noexcept {
  if (std::isnan(lower) || std::isnan(upper)) raise(r.inequality, lower + upper);
  raise(r.inequality, std::max({0.0, lower, -upper}));
  if (std::isfinite(lower)) raise(r.complementarity, lam_l * lower);
  if (std::isfinite(upper)) raise(r.complementarity, lam_u * upper);
}

// Position of row i among the soft rows idxs, or -1.
template <class Idx>
int soft_slot(const Idx& idxs, int i) noexcept {
  for (int j = 0; j < idxs.size(); ++j)
    if (idxs(j) == i) return j;
  return -1;
}

// The general rows c of one stage with their soft slacks: rows, slack signs, slack stationarity.
// G holds the QP's row data (lg, ug, idxs, Zl, Zu, zl, zu), L the solution's (lam_lg, lam_ug, sl,
// su, lam_sl, lam_su), each as references to one stage.
template <class C, class G, class L>
void general_rows(KktResidual& r, const C& c, const G& g, const L& l) noexcept {
  using Scalar = typename C::Scalar;
  constexpr Scalar inf = std::numeric_limits<Scalar>::infinity();
  for (int i = 0; i < c.size(); ++i) {
    const int j = soft_slot(g.idxs, i);
    const Scalar sl = j >= 0 ? l.sl(j) : Scalar(0), su = j >= 0 ? l.su(j) : Scalar(0);
    kkt_row(r, g.lg(i) - sl - c(i), g.ug(i) + su - c(i), l.lam_lg(i), l.lam_ug(i));
    if (j < 0) continue;
    if (std::isfinite(g.lg(i)))
      raise(r.stationarity, g.Zl(j) * sl + g.zl(j) - l.lam_lg(i) - l.lam_sl(j));
    if (std::isfinite(g.ug(i)))
      raise(r.stationarity, g.Zu(j) * su + g.zu(j) - l.lam_ug(i) - l.lam_su(j));
    kkt_row(r, -sl, inf, l.lam_sl(j), 0);
    kkt_row(r, -su, inf, l.lam_su(j), 0);
  }
}

// Box rows v[idx] in [lb, ub]; adds lam_u - lam_l to the gradient entries they bound.
template <class V, class I, class B, class G>
void box_rows(KktResidual& r, const V& v, const I& idx, const B& lb, const B& ub, const B& lam_l,
              const B& lam_u, G& grad) noexcept {
  for (int i = 0; i < idx.size(); ++i) {
    kkt_row(r, lb(i) - v(idx(i)), ub(i) - v(idx(i)), lam_l(i), lam_u(i));
    grad(idx(i)) += lam_u(i) - lam_l(i);
  }
}

template <class A, class B, class C>
struct RowData {
  const A& lg;
  const A& ug;
  const B& idxs;
  const C& Zl;
  const C& Zu;
  const C& zl;
  const C& zu;
};

template <class A, class C>
struct RowDuals {
  const A& lam_lg;
  const A& lam_ug;
  const C& sl;
  const C& su;
  const C& lam_sl;
  const C& lam_su;
};

template <class A, class B, class C>
auto row_data(const A& lg, const A& ug, const B& idxs, const C& Zl, const C& Zu, const C& zl,
              const C& zu) noexcept {
  return RowData<A, B, C>{lg, ug, idxs, Zl, Zu, zl, zu};
}
template <class A, class C>
auto row_duals(const A& lam_lg, const A& lam_ug, const C& sl, const C& su, const C& lam_sl,
               const C& lam_su) noexcept {
  return RowDuals<A, C>{lam_lg, lam_ug, sl, su, lam_sl, lam_su};
}

// Stage k < N: dynamics, stationarity in u_k (and in x_k for k > 0), every row of the stage.
template <Dims dm>
void stage_residual(KktResidual& r, const OcpQp<dm>& qp, const OcpQpSolution<dm>& s,
                    int k) noexcept {
  using Scalar = scalar_of<dm>;
  const auto& x = s.x[k];
  const auto& u = s.u[k];
  raise_all(r.equality, (qp.A[k] * x + qp.B[k] * u + qp.b[k] - s.x[k + 1]).eval());
  const Vec<dm.ng, Scalar> dual = s.lam_ug[k] - s.lam_lg[k];
  Vec<dm.nu, Scalar> gu = qp.R[k] * u + qp.S[k] * x + qp.r[k] + qp.B[k].transpose() * s.pi[k];
  if constexpr (dm.ng > 0) gu.noalias() += qp.D[k].transpose() * dual;
  box_rows(r, u, qp.idxbu[k], qp.lbu[k], qp.ubu[k], s.lam_lbu[k], s.lam_ubu[k], gu);
  raise_all(r.stationarity, gu);
  if (k > 0) {
    Vec<dm.nx, Scalar> gx = qp.Q[k] * x + qp.S[k].transpose() * u + qp.q[k] +
                    qp.A[k].transpose() * s.pi[k] - s.pi[k - 1];
    if constexpr (dm.ng > 0) gx.noalias() += qp.C[k].transpose() * dual;
    box_rows(r, x, qp.idxbx[k], qp.lbx[k], qp.ubx[k], s.lam_lbx[k], s.lam_ubx[k], gx);
    raise_all(r.stationarity, gx);
  }
  if constexpr (dm.ng > 0) {
    const Vec<dm.ng, Scalar> c = qp.C[k] * x + qp.D[k] * u;
    general_rows(r, c,
                 row_data(qp.lg[k], qp.ug[k], qp.idxs[k], qp.Zl[k], qp.Zu[k], qp.zl[k], qp.zu[k]),
                 row_duals(s.lam_lg[k], s.lam_ug[k], s.sl[k], s.su[k], s.lam_sl[k], s.lam_su[k]));
  }
}

template <Dims dm>
void terminal_residual(KktResidual& r, const OcpQp<dm>& qp, const OcpQpSolution<dm>& s) noexcept {
  using Scalar = scalar_of<dm>;
  constexpr int N = dm.N;
  const auto& x = s.x[N];
  Vec<dm.nx, Scalar> gx = qp.Q[N] * x + qp.q[N] - s.pi[N - 1];
  if constexpr (dm.ngN > 0) gx.noalias() += qp.CN.transpose() * (s.lam_ugN - s.lam_lgN);
  box_rows(r, x, qp.idxbx[N], qp.lbx[N], qp.ubx[N], s.lam_lbx[N], s.lam_ubx[N], gx);
  raise_all(r.stationarity, gx);
  if constexpr (dm.ngN > 0) {
    const Vec<dm.ngN, Scalar> c = qp.CN * x;
    general_rows(r, c, row_data(qp.lgN, qp.ugN, qp.idxsN, qp.ZlN, qp.ZuN, qp.zlN, qp.zuN),
                 row_duals(s.lam_lgN, s.lam_ugN, s.slN, s.suN, s.lam_slN, s.lam_suN));
  }
}

}  // namespace detail

// The residual of qp at the primal-dual point sol (ocp_qp.hpp's conventions).
template <Dims dm>
KktResidual ocp_qp_residual(const OcpQp<dm>& qp, const OcpQpSolution<dm>& sol) noexcept {
  KktResidual r;
  detail::raise_all(r.equality, (sol.x[0] - qp.x0).eval());
  for (int k = 0; k < dm.N; ++k) detail::stage_residual(r, qp, sol, k);
  detail::terminal_residual(r, qp, sol);
  return r;
}

}  // namespace ocpgen::qp
