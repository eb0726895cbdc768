#pragma once
// From the condensed solution back to the full one (and the full one into the condensed layout,
// for a warm start). The block's interior states follow from its dynamics; the interior dynamics
// multipliers from stationarity in the interior states (ocp_qp.hpp's Lagrangian):
//   pi_{k-1} = Q x_k + S'u_k + q + A'pi_k + C'(lam_ug - lam_lg) + P'(lam_ubx - lam_lbx),
// run backward from pi_{k0+M-1}, the condensed dynamics' multiplier (x_{k0+M} = Phi_M x_{k0} +
// Gam_M U + phi_M is the stage's last equation rewritten, so both have the same multiplier).
#include <cmath>

#include "ocpgen/linalg/all_finite.hpp"
#include "ocpgen/qp/partial_condensing.hpp"

namespace ocpgen::qp::detail {

// f(full part, condensed part) for every entry that both layouts hold: x at the block starts and
// at N, the stacked controls, pi at the block ends, every multiplier and soft slack.
template <Dims dm, int M, class Full, class Cond, class F>
void pair_solution_fields(Full& s, Cond& c, F&& f) {
  constexpr Dims cdm = condensed_dims<dm, M>();
  for (int blk = 0; blk < cdm.N; ++blk) {
    f(s.x[blk * M], c.x[blk]);
    f(s.pi[blk * M + M - 1], c.pi[blk]);
    f(s.lam_lbx[blk * M], c.lam_lbx[blk]);
    f(s.lam_ubx[blk * M], c.lam_ubx[blk]);
    for (int i = 0; i < M; ++i) {
      const int k = blk * M + i;
      f(s.u[k], c.u[blk].template segment<dm.nu>(i * dm.nu));
      f(s.lam_lbu[k], c.lam_lbu[blk].template segment<dm.nbu>(i * dm.nbu));
      f(s.lam_ubu[k], c.lam_ubu[blk].template segment<dm.nbu>(i * dm.nbu));
      f(s.lam_lg[k], c.lam_lg[blk].template segment<dm.ng>(i * dm.ng));
      f(s.lam_ug[k], c.lam_ug[blk].template segment<dm.ng>(i * dm.ng));
      f(s.sl[k], c.sl[blk].template segment<dm.ns>(i * dm.ns));
      f(s.su[k], c.su[blk].template segment<dm.ns>(i * dm.ns));
      f(s.lam_sl[k], c.lam_sl[blk].template segment<dm.ns>(i * dm.ns));
      f(s.lam_su[k], c.lam_su[blk].template segment<dm.ns>(i * dm.ns));
      if (i == 0) continue;
      const int row = M * dm.ng + (i - 1) * dm.nbx;
      f(s.lam_lbx[k], c.lam_lg[blk].template segment<dm.nbx>(row));
      f(s.lam_ubx[k], c.lam_ug[blk].template segment<dm.nbx>(row));
    }
  }
  f(s.x[dm.N], c.x[cdm.N]);
  f(s.lam_lbx[dm.N], c.lam_lbx[cdm.N]);
  f(s.lam_ubx[dm.N], c.lam_ubx[cdm.N]);
  f(s.lam_lgN, c.lam_lgN);
  f(s.lam_ugN, c.lam_ugN);
  f(s.slN, c.slN);
  f(s.suN, c.suN);
  f(s.lam_slN, c.lam_slN);
  f(s.lam_suN, c.lam_suN);
}

template <Dims dm, int M>
void condense_solution(const OcpQpSolution<dm>& sol, OcpQpSolution<condensed_dims<dm, M>()>& csol) {
  pair_solution_fields<dm, M>(sol, csol, [](const auto& full, auto&& cond) { cond = full; });
}

// The interior states of block blk by its dynamics, and its interior pi backward.
template <Dims dm, int M>
void expand_block(const OcpQp<dm>& qp, int blk, OcpQpSolution<dm>& sol) noexcept {
  const int k0 = blk * M;
  for (int i = 0; i + 1 < M; ++i) {
    const auto dyn = stage_dynamics(qp, k0 + i);
    sol.x[k0 + i + 1] = dyn.A * sol.x[k0 + i] + dyn.B * sol.u[k0 + i] + dyn.b;
  }
  for (int k = k0 + M - 1; k > k0; --k) {
    const auto c = stage_cost(qp, k);
    const auto rows = stage_rows(qp, k);
    Vec<dm.nx> p = c.Q * sol.x[k] + c.S.transpose() * sol.u[k] + c.q +
                   stage_dynamics(qp, k).A.transpose() * sol.pi[k];
    if constexpr (dm.ng > 0) p.noalias() += rows.C.transpose() * (sol.lam_ug[k] - sol.lam_lg[k]);
    for (int j = 0; j < dm.nbx; ++j) p(rows.idxbx(j)) += sol.lam_ubx[k](j) - sol.lam_lbx[k](j);
    sol.pi[k - 1] = p;
  }
}

// QP objective at the expanded point, as RiccatiIpm reports it (stage-0 terms included).
template <Dims dm>
double full_objective(const OcpQp<dm>& qp, const OcpQpSolution<dm>& sol) noexcept {
  auto slack = [](const SoftRows<dm.ns>& w, const auto& sl, const auto& su) {
    return 0.5 * sl.dot(w.Zl.cwiseProduct(sl)) + w.zl.dot(sl) + 0.5 * su.dot(w.Zu.cwiseProduct(su)) +
           w.zu.dot(su);
  };
  double obj = 0.0;
  for (int k = 0; k < dm.N; ++k) {
    const auto c = stage_cost(qp, k);
    const auto &x = sol.x[k], &u = sol.u[k];
    obj += 0.5 * x.dot(c.Q * x) + u.dot(c.S * x) + 0.5 * u.dot(c.R * u) + c.q.dot(x) + c.r.dot(u) +
           slack(soft_rows(qp, k), sol.sl[k], sol.su[k]);
  }
  const auto t = terminal_cost(qp);
  const SoftRows<dm.nsN> wN{qp.idxsN, qp.ZlN, qp.ZuN, qp.zlN, qp.zuN};
  return obj + 0.5 * sol.x[dm.N].dot(t.Q * sol.x[dm.N]) + t.q.dot(sol.x[dm.N]) +
         0.5 * sol.slN.dot(wN.Zl.cwiseProduct(sol.slN)) + wN.zl.dot(sol.slN) +
         0.5 * sol.suN.dot(wN.Zu.cwiseProduct(sol.suN)) + wN.zu.dot(sol.suN);
}

// The full solution from the condensed one. A non-finite result (a failed solve, NaN data) is
// replaced as RiccatiIpm does: zeros, every x = x0 if x0 is finite.
template <Dims dm, int M>
void expand_solution(const OcpQp<dm>& qp, const OcpQpSolution<condensed_dims<dm, M>()>& csol,
                     OcpQpSolution<dm>& sol) noexcept {
  pair_solution_fields<dm, M>(sol, csol, [](auto&& full, const auto& cond) { full = cond; });
  for (int blk = 0; blk < condensed_dims<dm, M>().N; ++blk) expand_block<dm, M>(qp, blk, sol);
  bool finite = true;
  for_each_field(sol, [&finite](const FieldTag&, const auto& v) {
    finite = finite && linalg::all_finite(v);
  });
  sol.objective = finite ? full_objective(qp, sol) : 0.0;
  if (finite && std::isfinite(sol.objective)) return;
  for_each_field(sol, [](const FieldTag&, auto& v) { v.setZero(); });
  if (linalg::all_finite(qp.x0))
    for (auto& x : sol.x) x = qp.x0;
  sol.objective = 0.0;
}

}  // namespace ocpgen::qp::detail
