#pragma once
// nlp::OcpNlp<M>: the multiple-shooting NLP's common layer under the RTI and the SQP solvers (as
// acados' ocp_nlp_common under sqp and sqp_rti): the iterate, one integrator workspace and a warm
// start per interval, the QP of the last linearisation with its solver, and the layer's state.
// Direct multiple shooting with piecewise-constant controls (Bock & Plitt 1984); the QP is written
// in the step (dx, du) from the iterate, slacks absolute. All memory is inside the object (large:
// keep it static or in one owner); no heap, no exceptions.
#include <array>
#include <limits>

#include "ocpgen/linalg/all_finite.hpp"
#include "ocpgen/integrators/integrator.hpp"
#include "ocpgen/model.hpp"
#include "ocpgen/nlp/hessian.hpp"
#include "ocpgen/nlp/iterate.hpp"
#include "ocpgen/nlp/kkt_residual.hpp"
#include "ocpgen/nlp/linearisation.hpp"
#include "ocpgen/nlp/regularisation.hpp"
#include "ocpgen/nlp/state.hpp"
#include "ocpgen/qp/ocp_qp.hpp"
#include "ocpgen/qp/riccati_ipm.hpp"
#include "ocpgen/status.hpp"

namespace ocpgen::nlp {

template <OcpModel M>
struct OcpNlp {
  using Model = M;
  using Scalar = scalar_t<M>;
  static constexpr int N = M::N, nx = M::nx, nu = M::nu, np = M::np, nh = M::nh, nhN = M::nhN;
  static constexpr qp::Dims dims = qp_dims<M>;
  using State = typename Iterate<M>::State;
  using Qp = qp::OcpQp<dims>;
  using QpSolution = qp::OcpQpSolution<dims>;

  Iterate<M> iterate;
  // Path-row values at the last linearisation point: k = 0..N-1, and at N.
  std::array<std::array<Scalar, nh>, N> h{};
  std::array<Scalar, nhN> hN{};
  // The trial point of a line search (the SQP's): the iterate plus a fraction of the QP's step.
  struct TrialPoint {
    typename Iterate<M>::States x;
    typename Iterate<M>::Controls u;
  };
  // One node's residual Jacobian while a linearisation (or the Hessian ladder, in a QP solve)
  // forms the Gauss-Newton blocks, or the SQP's trial point while it searches along a step: never
  // both live, since the SQP rebuilds its trial point from the step after every QP solve.
  union Workspace {
    ResidualJacobianScratch<M> jacobian;
    TrialPoint trial;
  } workspace{};
  NlpState state;
  Integrator<M> integrator;
  std::array<typename Integrator<M>::WarmStart, N> warm;
  Qp qp;
  QpSolution qp_solution;  // the last QP's solution: the step and its multipliers
  // Value-initialised: zeroed before first use, so nothing the QP reads is indeterminate.
  qp::RiccatiIpm<dims> ipm{};

  OcpNlp() noexcept;

  // The QP at the iterate with the Hessian `mode` asks for (the path rows' curvature where it is
  // not Gauss-Newton; the rest of an exact Hessian is the SQP's, model_curvature.hpp).
  Status linearise(HessianMode mode, Scalar regularisation, QpCounters& counters) noexcept;
  // The QP for the measured state x0 (embedded as the fixed x_0); a step that is not finite is a
  // numerical_failure. usable(s): a capped QP still gives a usable step when accept_capped says so.
  Status solve_qp(const State& x0, int max_iterations, bool accept_capped, QpCounters& counters) noexcept;
  static bool usable(Status s, bool accept_capped) noexcept {
    return s == Status::success || (accept_capped && s == Status::max_iterations);
  }
  // The model's right-hand side at (x0, u_0) is finite: the RTI's QP is linearised at the
  // predicted state, so a measured state where the model divides by zero would otherwise pass.
  bool model_defined_at(const State& x0) const noexcept;
  // Max-norm KKT residual of the NLP at the last linearisation with the iterate's multipliers
  // (kkt_residual.hpp; x0 is written into the QP as solve_qp does), or infinity if it is stale.
  Scalar kkt_residual(const State& x0) noexcept;
  // The iterate one interval forward; the new last interval starts where the old one ended, with
  // the duplicated control (where that integration fails, x_N is duplicated as well).
  void shift() noexcept;
  // Starts every integrator cold if a failure discarded the warm starts.
  void settle_warm_starts() noexcept;
  // The iterate rebuilt from a measured state x0: x0 at every node, controls clipped into their
  // bounds, multipliers zeroed, integrators cold.
  void reseat(const State& x0) noexcept;

 private:
  bool step_finite() const noexcept;
};

template <OcpModel M>
OcpNlp<M>::OcpNlp() noexcept {
  constexpr Scalar inf = std::numeric_limits<Scalar>::infinity();
  // Index data never changes; everything else is written by every linearisation.
  for (int k = 0; k <= N; ++k) {
    for (int i = 0; i < M::nbx; ++i) qp.idxbx[k](i) = M::idxbx[i];
    qp.lbx[k].setConstant(-inf);
    qp.ubx[k].setConstant(inf);
    qp.Q[k].setZero();
    qp.q[k].setZero();
  }
  for (int k = 0; k < N; ++k) {
    for (int i = 0; i < M::nbu; ++i) qp.idxbu[k](i) = M::idxbu[i];
    for (int i = 0; i < M::nsh; ++i) qp.idxs[k](i) = M::idxsh[i];
    qp.A[k].setZero(), qp.B[k].setZero(), qp.b[k].setZero(), qp.S[k].setZero(), qp.R[k].setZero(), qp.r[k].setZero();
    qp.lbu[k].setZero(), qp.ubu[k].setZero(), qp.C[k].setZero(), qp.D[k].setZero();
    qp.lg[k].setZero(), qp.ug[k].setZero(), qp.Zl[k].setZero(), qp.Zu[k].setZero();
    qp.zl[k].setZero(), qp.zu[k].setZero();
  }
  for (int i = 0; i < M::nshN; ++i) qp.idxsN(i) = M::idxshN[i];
  qp.CN.setZero(), qp.lgN.setZero(), qp.ugN.setZero(), qp.ZlN.setZero(), qp.ZuN.setZero();
  qp.zlN.setZero(), qp.zuN.setZero(), qp.x0.setZero();
  zero_solution(qp_solution);
}

template <OcpModel M>
Status OcpNlp<M>::linearise(HessianMode mode, scalar_t<M> regularisation, QpCounters& counters) noexcept {
  state.iterate_moved();
  ++state.revision;
  const auto& it = iterate;
  for (int k = 0; k <= N; ++k) {
    const bool finite = all_finite(it.p[k].data(), np) && all_finite(it.x[k].data(), nx) &&
                        (k == N || all_finite(it.u[k].data(), nu));
    if (!finite) return Status::nonfinite_input;
  }
  settle_warm_starts();
  for (int k = 0; k < N; ++k) {
    const Scalar *x = it.x[k].data(), *u = it.u[k].data(), *p = it.p[k].data();
    const Status s = integrator.integrate(warm[k], x, u, p, qp.b[k].data(), qp.A[k].data(), qp.B[k].data());
    if (s != Status::success) return s;
    for (int i = 0; i < nx; ++i) qp.b[k](i) -= it.x[k + 1][i];
    const bool cost_finite = stage_cost_blocks<M>(qp, k, x, u, p, regularisation, workspace.jacobian);
    if (!stage_constraint_rows<M>(qp, k, x, u, p, h[k]) || !cost_finite) return Status::numerical_failure;
  }
  const Scalar *xN = it.x[N].data(), *pN = it.p[N].data();
  const bool cost_finite = terminal_cost_blocks<M>(qp, xN, pN, regularisation, workspace.jacobian);
  if (!terminal_constraint_rows<M>(qp, xN, pN, hN) || !cost_finite) return Status::numerical_failure;
  state.qp = QpState::gauss_newton;
  state.failed_linearisations = 0;
  if (effective<M>(mode) != HessianMode::gauss_newton) add_curvature(*this, Projection::none, regularisation, counters);
  return Status::success;
}

template <OcpModel M>
Status OcpNlp<M>::solve_qp(const State& x0, int max_iterations, bool accept_capped, QpCounters& counters) noexcept {
  for (int i = 0; i < nx; ++i) qp.x0(i) = x0[i] - iterate.x[0][i];
  ipm.options().max_iterations = max_iterations;
  ++state.revision;
  const Status s = ipm.solve(qp, qp_solution);
  ++counters.qp_solves;
  counters.qp_status = s;
  counters.qp_iterations = ipm.stats().iterations;
  counters.qp_iterations_total += ipm.stats().iterations;
  if (s != Status::success && !usable(s, accept_capped)) return s;
  return step_finite() ? s : Status::numerical_failure;
}

template <OcpModel M>
bool OcpNlp<M>::step_finite() const noexcept {
  for (int k = 0; k <= N; ++k) {
    if (!all_finite(qp_solution.x[k].data(), nx)) return false;
  }
  for (int k = 0; k < N; ++k) {
    if (!all_finite(qp_solution.u[k].data(), nu)) return false;
  }
  return true;
}

template <OcpModel M>
bool OcpNlp<M>::model_defined_at(const State& x0) const noexcept {
  State f;
  M::ode(x0.data(), iterate.u[0].data(), iterate.p[0].data(), f.data());
  return all_finite(f.data(), nx);
}

template <OcpModel M>
scalar_t<M> OcpNlp<M>::kkt_residual(const State& x0) noexcept {
  if (!state.prepared()) return std::numeric_limits<Scalar>::infinity();
  return nlp::kkt_residual(qp, iterate.multipliers, x0.data(), iterate.x[0].data());
}

template <OcpModel M>
void OcpNlp<M>::shift() noexcept {
  iterate.shift();
  for (int k = 0; k + 1 < N; ++k) warm[k] = warm[k + 1];
  auto& it = iterate;
  State x_end;
  const Status s = integrator.integrate(warm[N - 1], it.x[N - 1].data(), it.u[N - 1].data(), it.p[N - 1].data(),
                                        x_end.data(), nullptr, nullptr);
  if (s == Status::success) it.x[N] = x_end;
  state.iterate_moved();
}

template <OcpModel M>
void OcpNlp<M>::settle_warm_starts() noexcept {
  if (state.warm != WarmStarts::discard) return;
  for (auto& w : warm) w.reset();
  state.warm = WarmStarts::usable;
}

template <OcpModel M>
void OcpNlp<M>::reseat(const State& x0) noexcept {
  for (auto& w : warm) w.reset();
  iterate.clamp_controls_to_bounds();
  for (auto& x : iterate.x) x = x0;
  zero_solution(iterate.multipliers);
  state.iterate_moved();
  state.failed_linearisations = 0;
}

}  // namespace ocpgen::nlp
