#pragma once
// RtiSolver::sqp: full SQP for verification, with the Gauss-Newton Hessian, optionally plus the
// path rows' curvature or the whole Lagrangian's Hessian (rti_curvature.hpp). Optionally
// (RtiOptions::sqp_settle_integration, implied by the Lagrangian Hessian) the NLP is the one with
// the exact collocation map: before each linearisation, and in every merit evaluation, each
// interval's integration is repeated until x_next settles (rti_detail::integrate_settled). With
// one warm-started call, as the RTI makes, the aircraft's defects were off by ~1e-8 (L1) after a
// trial step of 1e-3, and the L1 penalty (1.1e4 on the obstacle case) turned that into merit
// changes of ~5e-4 against predicted decreases of 2e-7: the line search saw noise (measured,
// docs/reference.md). Each iteration linearises, solves the QP and takes a
// step of length alpha found by backtracking on the exact L1 penalty merit
//   phi(w) = f(w) + sum soft penalties(w) + nu * (L1 norm of the violated hard constraints)
// with the slacks eliminated at their optimal values, Armijo condition
//   phi(w + alpha d) <= phi(w) + eta alpha D,   D = m(d) - m(0) - nu * infeasibility(w),
// where m is the QP model with its slacks eliminated the same way, evaluated at the step (Nocedal
// & Wright 2006, sec. 18.3, with the predicted reduction in place of the directional derivative);
// nu >= 1.1 max |multiplier| keeps phi exact (Han 1977).
//
// Two remedies for the Maratos effect and for rounding near the solution (both measured on the
// aircraft and the cart-pole, docs/reference.md):
// - Second-order correction (Nocedal & Wright 2006, sec. 15.6 and Algorithm 18.3): if the full
//   step fails the Armijo test, the QP is solved once more with every nonlinear row (continuity,
//   path rows) shifted by its second-order error at the trial point, c(w + d) - c(w) - J d, and
//   the corrected full step is tried with the same D before backtracking along d.
// - D is the exact model change at the step, not the QP solver's objective: an interior-point
//   solution's objective is off by about its complementarity, which near the solution is larger
//   than D and of either sign. A full step whose |D| is below what the test can resolve (the
//   merit's rounding, merit_resolution |phi|, plus the QP's inexactness, |QP objective - m(d)|)
//   cannot be judged by phi: it is taken unless phi rises by more than that.
#include <algorithm>
#include <cmath>
#include <limits>

#include "ocpgen/rti.hpp"

namespace ocpgen {

namespace rti_detail {

// L1/L2 penalty of violating lower <= h <= upper by the optimal slack.
inline double soft_penalty(double h, double lower, double upper, double zl, double zu, double Zl,
                           double Zu) noexcept {
  const double vl = std::max(0.0, lower - h), vu = std::max(0.0, h - upper);
  return zl * vl + 0.5 * Zl * vl * vl + zu * vu + 0.5 * Zu * vu * vu;
}

inline double violation(double v, double lower, double upper) noexcept {
  return std::max(0.0, lower - v) + std::max(0.0, v - upper);
}

// A change of the merit below this fraction of |phi| is rounding: phi sums a few thousand terms.
inline constexpr double merit_resolution = 1e-12;

// The QP model at the step d with the soft rows' slacks at their optimal values: the quadratic
// cost plus the slack penalties of the linearised soft rows (the m(d) of the Armijo test).
template <class Qp, class Sol>
double model_at_step(const Qp& q, const Sol& d) noexcept {
  constexpr auto dm = Qp::dims;
  double m = 0.0;
  for (int k = 0; k < dm.N; ++k) {
    const auto& dx = d.x[k];
    const auto& du = d.u[k];
    m += 0.5 * dx.dot(q.Q[k] * dx) + du.dot(q.S[k] * dx) + 0.5 * du.dot(q.R[k] * du) + q.q[k].dot(dx) +
         q.r[k].dot(du);
    if constexpr (dm.ns > 0) {
      const qp::Vec<dm.ng> g = q.C[k] * dx + q.D[k] * du;
      for (int j = 0; j < dm.ns; ++j) {
        const int i = q.idxs[k](j);
        m += soft_penalty(g(i), q.lg[k](i), q.ug[k](i), q.zl[k](j), q.zu[k](j), q.Zl[k](j), q.Zu[k](j));
      }
    }
  }
  const auto& dxN = d.x[dm.N];
  m += 0.5 * dxN.dot(q.Q[dm.N] * dxN) + q.q[dm.N].dot(dxN);
  if constexpr (dm.nsN > 0) {
    const qp::Vec<dm.ngN> g = q.CN * dxN;
    for (int j = 0; j < dm.nsN; ++j) {
      const int i = q.idxsN(j);
      m += soft_penalty(g(i), q.lgN(i), q.ugN(i), q.zlN(j), q.zuN(j), q.ZlN(j), q.ZuN(j));
    }
  }
  return m;
}

}  // namespace rti_detail

template <OcpModel M>
Status RtiSolver<M>::sqp(const State& x0) noexcept {
  const double start = now();
  stats_.sqp_iterations = 0;
  stats_.second_order_corrections = 0;
  stats_.curvature_steps = 0;
  if (!all_finite(x0.data(), nx)) return finish(Status::nonfinite_input);
  // The QP solved well below the KKT target: its residuals are the step's error, and the KKT
  // residual is measured with its multipliers, so a QP stopped at the target leaves the SQP
  // there (measured: pendulum fixed point moved by 8e-8, KKT stalling at 2.6e-8 with 1e-8 QPs).
  // A QP that fails at the tight tolerances is solved again at the user's (measured: the aircraft
  // U-turn's QPs stop with numerical_failure at 1e-10).
  const qp::IpmOptions qp_options_saved = ipm_.options();
  const qp::IpmOptions qp_options_tight = tightened(qp_options_saved);
  const bool exact_hessian = options_.sqp_exact_hessian && HasSecondDerivatives<M>;
  const bool settle = rti_detail::settles<M>(options_);
  double penalty = 0.0;
  Status s = Status::success;
  for (;;) {
    // The linearisation's one collocation call then starts from settled stages: its defects and
    // sensitivities are those of the collocation map the merit evaluates (a failure here leaves
    // a cold warm start and prepare() reports it).
    if (settle) {
      if (cold_start_) {
        for (auto& w : warm_) w.reset();
        cold_start_ = false;
      }
      for (int k = 0; k < N; ++k) {
        State x_end;
        rti_detail::integrate_settled<M>(integrator_, warm_[k], x_[k].data(), u_[k].data(), p_[k].data(),
                                         x_end.data());
      }
    }
    s = prepare(options_.sqp_constraint_curvature || exact_hessian);
    if (s != Status::success) break;
    stats_.kkt_residual = kkt_residual(x0);
    if (stats_.kkt_residual <= options_.sqp_tolerance) break;
    if (stats_.sqp_iterations >= options_.sqp_max_iterations) {
      s = Status::max_iterations;
      break;
    }
    if (options_.clock != nullptr && now() - start > options_.sqp_time_budget) {
      s = Status::deadline;
      break;
    }
    if (exact_hessian) {
      if (rti_detail::add_model_curvature<M>(qp_, duals_, integrator_, warm_, x_, u_, p_)) {
        curvature_in_qp_ = true;
      } else {
        use_gauss_newton_hessian();
        ++stats_.curvature_fallbacks;
      }
    }
    s = solve_sqp_qp(x0, qp_options_tight, qp_options_saved);
    if (!qp_usable(s)) break;
    penalty = std::max(penalty, 1.1 * max_multiplier() + 1e-8);
    const double model = rti_detail::model_at_step(qp_, qp_solution_);
    const double predicted = model - soft_penalty_at_linearisation() - penalty * infeasibility_at_linearisation();
    x_trial_ = x_;
    u_trial_ = u_;
    bool ok = true;
    const double phi0 = merit(x0, penalty, ok);
    // What the Armijo test cannot resolve: the merit's rounding, plus the QP's own inexactness
    // (its objective, with its interior slacks, against the model at its step).
    const double resolution = rti_detail::merit_resolution * std::max(1.0, std::abs(phi0)) +
                              std::abs(qp_solution_.objective - model);
    const auto sufficient = [&](double alpha, double phi) {
      return phi <= phi0 + options_.armijo * alpha * std::min(predicted, 0.0);
    };
    double alpha = 1.0;
    point_along_step(1.0, x_trial_, u_trial_);
    ok = true;
    double phi = merit(x0, penalty, ok);
    bool accepted = ok && (sufficient(1.0, phi) || (-predicted <= resolution && phi <= phi0 + resolution));
    if (!accepted && options_.second_order_correction) {
      duals_ = qp_solution_;  // d, kept while the corrected QP is solved (duals_ is rewritten below)
      if (shift_qp_by_second_order_error() && qp_usable(solve_sqp_qp(x0, qp_options_tight, qp_options_saved))) {
        point_along_step(1.0, x_trial_, u_trial_);
        ok = true;
        phi = merit(x0, penalty, ok);
        accepted = ok && sufficient(1.0, phi);
      }
      if (accepted) {
        ++stats_.second_order_corrections;
      } else {
        qp_solution_ = duals_;
      }
    }
    while (!accepted && alpha * 0.5 >= options_.min_step) {
      alpha *= 0.5;
      point_along_step(alpha, x_trial_, u_trial_);
      ok = true;
      phi = merit(x0, penalty, ok);
      accepted = ok && sufficient(alpha, phi);
    }
    if (!accepted) point_along_step(alpha, x_trial_, u_trial_);
    x_ = x_trial_;
    u_ = u_trial_;
    duals_ = qp_solution_;
    stats_.step_length = alpha;
    if (curvature_in_qp_) ++stats_.curvature_steps;
    ++stats_.sqp_iterations;
  }
  ipm_.options() = qp_options_saved;
  stats_.sqp_time = elapsed_since(start);
  return finish(s);
}

// sqp()'s QP tolerances: RtiOptions::sqp_qp_tolerance_ratio times the KKT target, or the user's
// where those are tighter.
template <OcpModel M>
qp::IpmOptions RtiSolver<M>::tightened(const qp::IpmOptions& user) const noexcept {
  const double t = options_.sqp_qp_tolerance_ratio * options_.sqp_tolerance;
  qp::IpmOptions o = user;
  o.tol_stat = std::min(o.tol_stat, t);
  o.tol_eq = std::min(o.tol_eq, t);
  o.tol_ineq = std::min(o.tol_ineq, t);
  o.tol_comp = std::min(o.tol_comp, t);
  return o;
}

// The QP at the tight tolerances, again at the user's if that fails (sqp()); if both fail with
// the constraint curvature in the Hessian, both again with a safer Hessian (rti_curvature.hpp).
template <OcpModel M>
Status RtiSolver<M>::solve_sqp_qp(const State& x0, const qp::IpmOptions& tight,
                                  const qp::IpmOptions& user) noexcept {
  Status s = Status::success;
  do {
    ipm_.options() = tight;
    s = solve_qp(x0);
    if (!qp_usable(s)) {
      ipm_.options() = user;
      s = solve_qp(x0);
    }
  } while (!qp_usable(s) && weaken_hessian());
  return s;
}

// The QP's nonlinear rows shifted by their second-order error at the trial point (the full
// step): b_k += c_k(w + d) - (b_k + A_k dx_k + B_k du_k - dx_{k+1}), and the path rows' bounds
// by h(w + d) - (h(w) + C dx + D du). The next preparation() rebuilds the QP. False if an
// integration fails.
template <OcpModel M>
bool RtiSolver<M>::shift_qp_by_second_order_error() noexcept {
  State x_end;
  qp::Vec<nh> h;
  qp::Mat<nh, nx> Jhx;
  qp::Mat<nh, nu> Jhu;
  for (int k = 0; k < N; ++k) {
    const double* x = x_trial_[k].data();
    const double* u = u_trial_[k].data();
    const double* p = p_[k].data();
    if (rti_detail::integrate_for_sqp<M>(integrator_, warm_[k], x, u, p, x_end.data(), options_) != Status::success)
      return false;
    const qp::Vec<nx> linear = qp_.b[k] + qp_.A[k] * qp_solution_.x[k] + qp_.B[k] * qp_solution_.u[k] -
                               qp_solution_.x[k + 1];
    for (int i = 0; i < nx; ++i) qp_.b[k](i) += x_end[i] - x_trial_[k + 1][i] - linear(i);
    M::stage_constraint(x, u, p, h.data(), Jhx.data(), Jhu.data());
    const qp::Vec<nh> moved = qp_.C[k] * qp_solution_.x[k] + qp_.D[k] * qp_solution_.u[k];
    for (int i = 0; i < nh; ++i) {
      const double shift = h(i) - h_[k][i] - moved(i);
      qp_.lg[k](i) -= shift;
      qp_.ug[k](i) -= shift;
    }
  }
  qp::Vec<nhN> hN;
  qp::Mat<nhN, nx> JhN;
  M::terminal_constraint(x_trial_[N].data(), p_[N].data(), hN.data(), JhN.data());
  const qp::Vec<nhN> movedN = qp_.CN * qp_solution_.x[N];
  for (int i = 0; i < nhN; ++i) {
    const double shift = hN(i) - hN_[i] - movedN(i);
    qp_.lgN(i) -= shift;
    qp_.ugN(i) -= shift;
  }
  return true;
}

// The merit function at (x_trial_, u_trial_); ok = false if an integration failed.
template <OcpModel M>
double RtiSolver<M>::merit(const State& x0, double penalty, bool& ok) noexcept {
  double cost = 0.0, infeasibility = 0.0;
  for (int i = 0; i < nx; ++i) infeasibility += std::abs(x0[i] - x_trial_[0][i]);
  State x_end;
  qp::Vec<M::ny> r, w;
  qp::Mat<M::ny, nx> Jrx;
  qp::Mat<M::ny, nu> Jru;
  qp::Vec<nh> h, lh, uh;
  qp::Mat<nh, nx> Jhx;
  qp::Mat<nh, nu> Jhu;
  qp::Vec<M::nsh> zl, zu, Zl, Zu;
  qp::Vec<M::nbx> lbx, ubx;
  qp::Vec<M::nbu> lbu, ubu;
  for (int k = 0; k < N; ++k) {
    const double* x = x_trial_[k].data();
    const double* u = u_trial_[k].data();
    const double* p = p_[k].data();
    if (rti_detail::integrate_for_sqp<M>(integrator_, warm_[k], x, u, p, x_end.data(), options_) != Status::success) {
      ok = false;
      return std::numeric_limits<double>::infinity();
    }
    for (int i = 0; i < nx; ++i) infeasibility += std::abs(x_end[i] - x_trial_[k + 1][i]);
    M::stage_residual(x, u, p, r.data(), Jrx.data(), Jru.data());
    M::stage_weights(p, w.data());
    cost += 0.5 * (w.array() * r.array().square()).sum();
    M::stage_constraint(x, u, p, h.data(), Jhx.data(), Jhu.data());
    M::stage_constraint_bounds(p, lh.data(), uh.data());
    M::stage_slack_weights(p, zl.data(), zu.data(), Zl.data(), Zu.data());
    for (int i = 0; i < nh; ++i) {
      const int j = rti_detail::soft_slot(M::idxsh, i);
      if (j >= 0) {
        cost += rti_detail::soft_penalty(h(i), lh(i), uh(i), zl(j), zu(j), Zl(j), Zu(j));
      } else {
        infeasibility += rti_detail::violation(h(i), lh(i), uh(i));
      }
    }
    M::control_bounds(p, lbu.data(), ubu.data());
    for (int i = 0; i < M::nbu; ++i)
      infeasibility += rti_detail::violation(u[M::idxbu[i]], lbu(i), ubu(i));
  }
  for (int k = 1; k <= N; ++k) {
    M::state_bounds(p_[k].data(), lbx.data(), ubx.data());
    for (int i = 0; i < M::nbx; ++i) {
      infeasibility += rti_detail::violation(x_trial_[k][M::idxbx[i]], lbx(i), ubx(i));
    }
  }
  qp::Vec<M::nyN> rN, wN;
  qp::Mat<M::nyN, nx> JrN;
  qp::Vec<nhN> hN, lhN, uhN;
  qp::Mat<nhN, nx> JhN;
  qp::Vec<M::nshN> zlN, zuN, ZlN, ZuN;
  const double* xN = x_trial_[N].data();
  const double* pN = p_[N].data();
  M::terminal_residual(xN, pN, rN.data(), JrN.data());
  M::terminal_weights(pN, wN.data());
  cost += 0.5 * (wN.array() * rN.array().square()).sum();
  M::terminal_constraint(xN, pN, hN.data(), JhN.data());
  M::terminal_constraint_bounds(pN, lhN.data(), uhN.data());
  M::terminal_slack_weights(pN, zlN.data(), zuN.data(), ZlN.data(), ZuN.data());
  for (int i = 0; i < nhN; ++i) {
    const int j = rti_detail::soft_slot(M::idxshN, i);
    if (j >= 0) {
      cost += rti_detail::soft_penalty(hN(i), lhN(i), uhN(i), zlN(j), zuN(j), ZlN(j), ZuN(j));
    } else {
      infeasibility += rti_detail::violation(hN(i), lhN(i), uhN(i));
    }
  }
  const double value = cost + penalty * infeasibility;
  ok = ok && std::isfinite(value);
  return value;
}

// L1 norm of the hard-constraint violation at the linearisation point, from the QP data (the
// zero step): dynamics defects, x0 - x_0, hard rows and boxes.
template <OcpModel M>
double RtiSolver<M>::infeasibility_at_linearisation() const noexcept {
  double v = qp_.x0.template lpNorm<1>();
  for (int k = 0; k < N; ++k) {
    v += qp_.b[k].template lpNorm<1>();
    for (int i = 0; i < nh; ++i) {
      if (rti_detail::soft_slot(M::idxsh, i) < 0)
        v += rti_detail::violation(0.0, qp_.lg[k](i), qp_.ug[k](i));
    }
    for (int i = 0; i < M::nbu; ++i) v += rti_detail::violation(0.0, qp_.lbu[k](i), qp_.ubu[k](i));
  }
  for (int k = 1; k <= N; ++k) {
    for (int i = 0; i < M::nbx; ++i) v += rti_detail::violation(0.0, qp_.lbx[k](i), qp_.ubx[k](i));
  }
  for (int i = 0; i < nhN; ++i) {
    if (rti_detail::soft_slot(M::idxshN, i) < 0)
      v += rti_detail::violation(0.0, qp_.lgN(i), qp_.ugN(i));
  }
  return v;
}

// The QP model's value at the zero step: only the soft rows' optimal slack penalties remain.
template <OcpModel M>
double RtiSolver<M>::soft_penalty_at_linearisation() const noexcept {
  double v = 0.0;
  for (int k = 0; k < N; ++k) {
    for (int j = 0; j < M::nsh; ++j) {
      const int i = M::idxsh[j];
      v += rti_detail::soft_penalty(0.0, qp_.lg[k](i), qp_.ug[k](i), qp_.zl[k](j), qp_.zu[k](j),
                                    qp_.Zl[k](j), qp_.Zu[k](j));
    }
  }
  for (int j = 0; j < M::nshN; ++j) {
    const int i = M::idxshN[j];
    v += rti_detail::soft_penalty(0.0, qp_.lgN(i), qp_.ugN(i), qp_.zlN(j), qp_.zuN(j), qp_.ZlN(j),
                                  qp_.ZuN(j));
  }
  return v;
}

template <OcpModel M>
double RtiSolver<M>::max_multiplier() const noexcept {
  const QpSolution& d = qp_solution_;
  double m = 0.0;
  auto raise = [&m](const auto& stages) {
    for (const auto& v : stages) {
      if (v.size() > 0) m = std::max(m, v.cwiseAbs().maxCoeff());
    }
  };
  raise(d.pi);
  raise(d.lam_lbx);
  raise(d.lam_ubx);
  raise(d.lam_lbu);
  raise(d.lam_ubu);
  raise(d.lam_lg);
  raise(d.lam_ug);
  if (nhN > 0) m = std::max({m, d.lam_lgN.cwiseAbs().maxCoeff(), d.lam_ugN.cwiseAbs().maxCoeff()});
  return m;
}

}  // namespace ocpgen
