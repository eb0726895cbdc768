#pragma once
// RtiSolver: construction, guesses and the three RTI phases preparation / feedback / shift.
#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>

#include "ocpgen/rti.hpp"

namespace ocpgen {

namespace rti_detail {

// Stage-wise data one interval forward; the last entry is kept (duplicated).
template <class T, std::size_t n>
void shift_stages(std::array<T, n>& a) noexcept {
  for (std::size_t k = 0; k + 1 < n; ++k) a[k] = a[k + 1];
}

template <qp::Dims dm>
void zero_solution(qp::OcpQpSolution<dm>& s) noexcept {
  auto zero = [](auto& stages) {
    for (auto& v : stages) v.setZero();
  };
  zero(s.x);
  zero(s.u);
  zero(s.pi);
  zero(s.lam_lbx);
  zero(s.lam_ubx);
  zero(s.lam_lbu);
  zero(s.lam_ubu);
  zero(s.lam_lg);
  zero(s.lam_ug);
  zero(s.sl);
  zero(s.su);
  zero(s.lam_sl);
  zero(s.lam_su);
  s.lam_lgN.setZero();
  s.lam_ugN.setZero();
  s.slN.setZero();
  s.suN.setZero();
  s.lam_slN.setZero();
  s.lam_suN.setZero();
  s.objective = 0.0;
}

}  // namespace rti_detail

template <OcpModel M>
RtiSolver<M>::RtiSolver() noexcept {
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (auto& p : p_) p = M::default_parameters;
  for (auto& x : x_) x.fill(0.0);
  for (auto& u : u_) u.fill(0.0);
  x_trial_ = x_;
  u_trial_ = u_;
  // Index data never changes; everything else is written by every preparation().
  for (int k = 0; k <= N; ++k) {
    for (int i = 0; i < M::nbx; ++i) qp_.idxbx[k](i) = M::idxbx[i];
    qp_.lbx[k].setConstant(-inf);
    qp_.ubx[k].setConstant(inf);
    qp_.Q[k].setZero();
    qp_.q[k].setZero();
  }
  for (int k = 0; k < N; ++k) {
    for (int i = 0; i < M::nbu; ++i) qp_.idxbu[k](i) = M::idxbu[i];
    for (int i = 0; i < M::nsh; ++i) qp_.idxs[k](i) = M::idxsh[i];
    qp_.A[k].setZero();
    qp_.B[k].setZero();
    qp_.b[k].setZero();
    qp_.S[k].setZero();
    qp_.R[k].setZero();
    qp_.r[k].setZero();
    qp_.lbu[k].setZero();
    qp_.ubu[k].setZero();
    qp_.C[k].setZero();
    qp_.D[k].setZero();
    qp_.lg[k].setZero();
    qp_.ug[k].setZero();
    qp_.Zl[k].setZero();
    qp_.Zu[k].setZero();
    qp_.zl[k].setZero();
    qp_.zu[k].setZero();
  }
  for (int i = 0; i < M::nshN; ++i) qp_.idxsN(i) = M::idxshN[i];
  qp_.CN.setZero();
  qp_.lgN.setZero();
  qp_.ugN.setZero();
  qp_.ZlN.setZero();
  qp_.ZuN.setZero();
  qp_.zlN.setZero();
  qp_.zuN.setZero();
  qp_.x0.setZero();
  rti_detail::zero_solution(duals_);
  rti_detail::zero_solution(qp_solution_);
}

template <OcpModel M>
void RtiSolver<M>::set_state_guess(int k, const State& x) noexcept {
  x_[k] = x;
  prepared_ = false;
}

template <OcpModel M>
void RtiSolver<M>::set_control_guess(int k, const Control& u) noexcept {
  u_[k] = u;
  prepared_ = false;
}

template <OcpModel M>
Status RtiSolver<M>::preparation() noexcept {
  return prepare(options_.rti_constraint_curvature);
}

template <OcpModel M>
Status RtiSolver<M>::prepare(bool curvature) noexcept {
  const double start = now();
  ++stats_.preparations;
  prepared_ = false;
  Status s = Status::success;
  for (int k = 0; k <= N && s == Status::success; ++k) {
    const bool finite = all_finite(p_[k].data(), np) && all_finite(x_[k].data(), nx) &&
                        (k == N || all_finite(u_[k].data(), nu));
    if (!finite) s = Status::nonfinite_input;
  }
  if (s == Status::success) {
    if (cold_start_) {
      for (auto& w : warm_) w.reset();
      cold_start_ = false;
    }
    s = linearise(curvature);
  }
  prepared_ = s == Status::success;
  if (prepared_) failed_preparations_ = 0;
  preparation_status_ = s;
  stats_.preparation_time = elapsed_since(start);
  return finish(s);
}

template <OcpModel M>
Status RtiSolver<M>::feedback(const State& x0, Control& u0) noexcept {
  const double start = now();
  ++stats_.feedbacks;
  u0 = u_[0];  // the safe control, unless a usable QP step arrives
  Status s = all_finite(x0.data(), nx) ? Status::success : Status::nonfinite_input;
  if (s == Status::success && !prepared_) s = prepare_for_feedback(x0);
  if (s == Status::success && !model_defined_at(x0)) s = Status::numerical_failure;
  if (s == Status::success) {
    s = solve_qp(x0);
    while (!qp_usable(s) && weaken_hessian()) s = solve_qp(x0);
  }
  if (qp_usable(s)) {
    point_along_step(1.0, x_, u_);
    if (s != Status::success) clamp_controls_to_bounds();
    x_[0] = x0;
    duals_ = qp_solution_;
    prepared_ = false;  // the QP belongs to the previous iterate now
    u0 = u_[0];
  }
  stats_.feedback_time = elapsed_since(start);
  return finish(s);
}

template <OcpModel M>
void RtiSolver<M>::shift() noexcept {
  ++stats_.shifts;
  for (int k = 0; k < N; ++k) x_[k] = x_[k + 1];
  for (int k = 0; k + 1 < N; ++k) {
    u_[k] = u_[k + 1];  // u_[N-1] stays: the last control is duplicated
    warm_[k] = warm_[k + 1];
  }
  // The new last interval starts where the old one ended, with the duplicated control.
  State x_end;
  const Status s = integrator_.integrate(warm_[N - 1], x_[N - 1].data(), u_[N - 1].data(),
                                         p_[N - 1].data(), x_end.data(), nullptr, nullptr);
  if (s == Status::success) x_[N] = x_end;  // otherwise x_N is duplicated as well
  rti_detail::shift_stages(duals_.x);
  rti_detail::shift_stages(duals_.u);
  rti_detail::shift_stages(duals_.pi);
  rti_detail::shift_stages(duals_.lam_lbx);
  rti_detail::shift_stages(duals_.lam_ubx);
  rti_detail::shift_stages(duals_.lam_lbu);
  rti_detail::shift_stages(duals_.lam_ubu);
  rti_detail::shift_stages(duals_.lam_lg);
  rti_detail::shift_stages(duals_.lam_ug);
  rti_detail::shift_stages(duals_.sl);
  rti_detail::shift_stages(duals_.su);
  rti_detail::shift_stages(duals_.lam_sl);
  rti_detail::shift_stages(duals_.lam_su);
  prepared_ = false;
}

template <OcpModel M>
Status RtiSolver<M>::solve_qp(const State& x0) noexcept {
  for (int i = 0; i < nx; ++i) qp_.x0(i) = x0[i] - x_[0][i];
  ipm_.options().max_iterations = options_.qp_max_iterations;
  const Status s = ipm_.solve(qp_, qp_solution_);
  ++stats_.qp_solves;
  stats_.qp_status = s;
  stats_.qp_iterations = ipm_.stats().iterations;
  stats_.qp_iterations_total += ipm_.stats().iterations;
  if (s != Status::success && !qp_usable(s)) return s;
  return step_finite() ? s : Status::numerical_failure;
}

// A capped QP still gives a usable step in bounded-time mode; every other failure does not.
template <OcpModel M>
bool RtiSolver<M>::qp_usable(Status s) const noexcept {
  return s == Status::success || (options_.accept_capped_qp && s == Status::max_iterations);
}

template <OcpModel M>
bool RtiSolver<M>::step_finite() const noexcept {
  for (int k = 0; k <= N; ++k) {
    if (!all_finite(qp_solution_.x[k].data(), nx)) return false;
  }
  for (int k = 0; k < N; ++k) {
    if (!all_finite(qp_solution_.u[k].data(), nu)) return false;
  }
  return true;
}

// The measured state is in the model's domain: its right-hand side at (x0, the plan's first
// control) is finite. A state where the model divides by zero (zero airspeed, a degenerate
// attitude) would otherwise pass: the RTI's QP is linearised at the predicted state, not at x0.
template <OcpModel M>
bool RtiSolver<M>::model_defined_at(const State& x0) const noexcept {
  State f;
  M::ode(x0.data(), u_[0].data(), p_[0].data(), f.data());
  return all_finite(f.data(), nx);
}

// feedback()'s preparation, with the iterate rebuilt after RtiOptions::reseat_after_failures
// linearisations in a row failed at finite data.
template <OcpModel M>
Status RtiSolver<M>::prepare_for_feedback(const State& x0) noexcept {
  const Status s = preparation();
  if (s != Status::numerical_failure) return s;
  ++failed_preparations_;
  const int limit = options_.reseat_after_failures;
  if (limit <= 0 || failed_preparations_ < limit || !model_defined_at(x0)) return s;
  reseat_iterate(x0);
  return preparation();
}

// The iterate from the measured state: x0 at every node (each interval then starts where the
// model is defined; integrating the old plan's controls from x0 instead can leave the domain
// again, measured on the aircraft flying backwards), the plan's controls clipped into their
// bounds, the multipliers zeroed, the integrators started cold.
template <OcpModel M>
void RtiSolver<M>::reseat_iterate(const State& x0) noexcept {
  ++stats_.iterate_resets;
  failed_preparations_ = 0;
  for (auto& w : warm_) w.reset();
  clamp_controls_to_bounds();
  for (auto& x : x_) x = x0;
  rti_detail::zero_solution(duals_);
  prepared_ = false;
}

// An interior-point iterate stopped by its cap may lie outside its bounds: the controls of a
// capped step are clipped into the control bounds, so the applied control is one the actuators
// accept (a converged QP meets them to its tolerance, and is left as it is).
template <OcpModel M>
void RtiSolver<M>::clamp_controls_to_bounds() noexcept {
  qp::Vec<M::nbu> lb, ub;
  for (int k = 0; k < N; ++k) {
    M::control_bounds(p_[k].data(), lb.data(), ub.data());
    for (int i = 0; i < M::nbu; ++i) {
      double& v = u_[k][M::idxbu[i]];
      v = std::min(std::max(v, lb(i)), ub(i));
    }
  }
}

template <OcpModel M>
void RtiSolver<M>::point_along_step(double alpha, std::array<State, N + 1>& x,
                                    std::array<Control, N>& u) const noexcept {
  for (int k = 0; k <= N; ++k) {
    for (int i = 0; i < nx; ++i) x[k][i] = x_[k][i] + alpha * qp_solution_.x[k](i);
  }
  for (int k = 0; k < N; ++k) {
    for (int i = 0; i < nu; ++i) u[k][i] = u_[k][i] + alpha * qp_solution_.u[k](i);
  }
}

template <OcpModel M>
double RtiSolver<M>::elapsed_since(double start) const noexcept {
  return options_.clock != nullptr ? options_.clock() - start : 0.0;
}

template <OcpModel M>
Status RtiSolver<M>::finish(Status s) noexcept {
  stats_.status = s;
  if (s != Status::success) {
    ++stats_.failures;
    cold_start_ = cold_start_ || s != Status::max_iterations;
  }
  return s;
}

}  // namespace ocpgen
