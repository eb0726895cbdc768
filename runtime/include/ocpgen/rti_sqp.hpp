#pragma once
// RtiSolver::sqp: full Gauss-Newton SQP for verification. Each iteration linearises, solves the
// QP and takes a step of length alpha found by backtracking on the exact L1 penalty merit
//   phi(w) = f(w) + sum soft penalties(w) + nu * (L1 norm of the violated hard constraints)
// with the slacks eliminated at their optimal values, Armijo condition
//   phi(w + alpha d) <= phi(w) + eta alpha D,   D = m(d) - m(0) - nu * infeasibility(w),
// where m is the QP model (Nocedal & Wright 2006, sec. 18.3, with the predicted reduction in
// place of the directional derivative); nu >= 1.1 max |multiplier| keeps phi exact (Han 1977).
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

}  // namespace rti_detail

template <OcpModel M>
Status RtiSolver<M>::sqp(const State& x0) noexcept {
  const double start = now();
  stats_.sqp_iterations = 0;
  if (!all_finite(x0.data(), nx)) return finish(Status::nonfinite_input);
  double penalty = 0.0;
  Status s = Status::success;
  for (;;) {
    s = preparation();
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
    s = solve_qp(x0);
    if (!qp_usable(s)) break;
    penalty = std::max(penalty, 1.1 * max_multiplier() + 1e-8);
    const double predicted = qp_solution_.objective - soft_penalty_at_linearisation() -
                             penalty * infeasibility_at_linearisation();
    x_trial_ = x_;
    u_trial_ = u_;
    bool ok = true;
    const double phi0 = merit(x0, penalty, ok);
    double alpha = 1.0;
    for (;;) {
      for (int k = 0; k <= N; ++k) {
        for (int i = 0; i < nx; ++i) x_trial_[k][i] = x_[k][i] + alpha * qp_solution_.x[k](i);
      }
      for (int k = 0; k < N; ++k) {
        for (int i = 0; i < nu; ++i) u_trial_[k][i] = u_[k][i] + alpha * qp_solution_.u[k](i);
      }
      ok = true;
      const double phi = merit(x0, penalty, ok);
      const bool accepted = ok && phi <= phi0 + options_.armijo * alpha * std::min(predicted, 0.0);
      if (accepted || alpha * 0.5 < options_.min_step) break;
      alpha *= 0.5;
    }
    x_ = x_trial_;
    u_ = u_trial_;
    duals_ = qp_solution_;
    stats_.step_length = alpha;
    ++stats_.sqp_iterations;
  }
  stats_.sqp_time = elapsed_since(start);
  return finish(s);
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
    if (integrator_.integrate(warm_[k], x, u, p, x_end.data(), nullptr, nullptr) !=
        Status::success) {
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
