#pragma once
// Value-only evaluation of the multiple-shooting NLP at a point: its objective (the weighted
// least-squares residuals plus the soft rows' L1/L2 penalties at their optimal slacks) and the L1
// norm of its hard-constraint violation (hard path rows, control and state boxes; the dynamics'
// defects belong to whoever integrates). The SQP's merit function (Nocedal & Wright 2006,
// sec. 18.3), the Ipopt reference and the examples' cost meters all evaluate the NLP through
// these, so they measure one function.
#include <algorithm>
#include <array>

#include "ocpgen/model.hpp"
#include "ocpgen/qp/ocp_qp.hpp"

namespace ocpgen::nlp {

// L1/L2 penalty of violating lower <= h <= upper by the optimal slack.
template <class Scalar>
Scalar soft_penalty(Scalar h, Scalar lower, Scalar upper, Scalar zl, Scalar zu, Scalar Zl, Scalar Zu) noexcept {
  const Scalar vl = std::max(Scalar(0), lower - h), vu = std::max(Scalar(0), h - upper);
  constexpr Scalar half = 0.5;
  return zl * vl + half * Zl * vl * vl + zu * vu + half * Zu * vu * vu;
}

template <class Scalar>
Scalar violation(Scalar v, Scalar lower, Scalar upper) noexcept {
  return std::max(Scalar(0), lower - v) + std::max(Scalar(0), v - upper);
}

// Position of row i among the soft rows idxs (std::array or Eigen vector), or -1.
template <class Idx>
int soft_slot(const Idx& idxs, int i) noexcept {
  for (int j = 0; j < static_cast<int>(idxs.size()); ++j) {
    if (idxs[j] == i) return j;
  }
  return -1;
}

// 1/2 sum_i w_i r_i^2.
template <int n, class Scalar>
Scalar least_squares(const qp::Vec<n, Scalar>& r, const qp::Vec<n, Scalar>& w) noexcept {
  return Scalar(0.5) * (w.array() * r.array().square()).sum();
}

// The model's residuals and path rows by value: its value-only functions where it has them,
// else its full functions with the Jacobians written to scratch here.
template <OcpModel M, class Scalar = scalar_t<M>>
void stage_residual_value(const Scalar* x, const Scalar* u, const Scalar* p, Scalar* r) noexcept {
  if constexpr (requires { M::stage_residual_value(x, u, p, r); }) {
    M::stage_residual_value(x, u, p, r);
  } else {
    qp::Mat<M::ny, M::nx, Scalar> Jx;
    qp::Mat<M::ny, M::nu, Scalar> Ju;
    M::stage_residual(x, u, p, r, Jx.data(), Ju.data());
  }
}

template <OcpModel M, class Scalar = scalar_t<M>>
void terminal_residual_value(const Scalar* x, const Scalar* p, Scalar* r) noexcept {
  if constexpr (requires { M::terminal_residual_value(x, p, r); }) {
    M::terminal_residual_value(x, p, r);
  } else {
    qp::Mat<M::nyN, M::nx, Scalar> Jx;
    M::terminal_residual(x, p, r, Jx.data());
  }
}

template <OcpModel M, class Scalar = scalar_t<M>>
void stage_constraint_value(const Scalar* x, const Scalar* u, const Scalar* p, Scalar* h) noexcept {
  if constexpr (requires { M::stage_constraint_value(x, u, p, h); }) {
    M::stage_constraint_value(x, u, p, h);
  } else {
    qp::Mat<M::nh, M::nx, Scalar> Jx;
    qp::Mat<M::nh, M::nu, Scalar> Ju;
    M::stage_constraint(x, u, p, h, Jx.data(), Ju.data());
  }
}

template <OcpModel M, class Scalar = scalar_t<M>>
void terminal_constraint_value(const Scalar* x, const Scalar* p, Scalar* h) noexcept {
  if constexpr (requires { M::terminal_constraint_value(x, p, h); }) {
    M::terminal_constraint_value(x, p, h);
  } else {
    qp::Mat<M::nhN, M::nx, Scalar> Jx;
    M::terminal_constraint(x, p, h, Jx.data());
  }
}

// Running sums over nodes. objective = least_squares + soft_penalty, summed in node order (each
// part is also kept on its own for reports); infeasibility is the L1 violation of hard rows.
template <class Scalar = double>
struct NlpValue {
  Scalar objective = 0, least_squares = 0, soft_penalty = 0, infeasibility = 0;
};

namespace detail {

// Path rows h within [lh, uh]: soft ones (idxs) add their penalty, hard ones their violation.
template <int n, int ns, class Idx, class Scalar>
void add_rows(NlpValue<Scalar>& v, const qp::Vec<n, Scalar>& h, const qp::Vec<n, Scalar>& lh, const qp::Vec<n, Scalar>& uh,
              const Idx& idxs, const qp::Vec<ns, Scalar>& zl, const qp::Vec<ns, Scalar>& zu,
              const qp::Vec<ns, Scalar>& Zl, const qp::Vec<ns, Scalar>& Zu) noexcept {
  for (int i = 0; i < n; ++i) {
    const int j = soft_slot(idxs, i);
    if (j >= 0) {
      const Scalar s = soft_penalty(h(i), lh(i), uh(i), zl(j), zu(j), Zl(j), Zu(j));
      v.objective += s;
      v.soft_penalty += s;
    } else {
      v.infeasibility += violation(h(i), lh(i), uh(i));
    }
  }
}

}  // namespace detail

// Stage k < N at (x, u): its residuals, its path rows, its control box.
template <OcpModel M, class Scalar = scalar_t<M>>
void add_stage_value(NlpValue<Scalar>& v, const Scalar* x, const Scalar* u, const Scalar* p) noexcept {
  qp::Vec<M::ny, Scalar> r, w;
  stage_residual_value<M>(x, u, p, r.data());
  M::stage_weights(p, w.data());
  const Scalar ls = least_squares<M::ny>(r, w);
  v.objective += ls;
  v.least_squares += ls;
  qp::Vec<M::nh, Scalar> h, lh, uh;
  qp::Vec<M::nsh, Scalar> zl, zu, Zl, Zu;
  stage_constraint_value<M>(x, u, p, h.data());
  M::stage_constraint_bounds(p, lh.data(), uh.data());
  M::stage_slack_weights(p, zl.data(), zu.data(), Zl.data(), Zu.data());
  detail::add_rows<M::nh, M::nsh>(v, h, lh, uh, M::idxsh, zl, zu, Zl, Zu);
  qp::Vec<M::nbu, Scalar> lbu, ubu;
  M::control_bounds(p, lbu.data(), ubu.data());
  for (int i = 0; i < M::nbu; ++i) v.infeasibility += violation(u[M::idxbu[i]], lbu(i), ubu(i));
}

// The state box of node k >= 1 (x_0 is fixed by the initial-value embedding).
template <OcpModel M, class Scalar = scalar_t<M>>
void add_state_box_value(NlpValue<Scalar>& v, const Scalar* x, const Scalar* p) noexcept {
  qp::Vec<M::nbx, Scalar> lbx, ubx;
  M::state_bounds(p, lbx.data(), ubx.data());
  for (int i = 0; i < M::nbx; ++i) v.infeasibility += violation(x[M::idxbx[i]], lbx(i), ubx(i));
}

// The terminal node's residuals and path rows (its state box: add_state_box_value).
template <OcpModel M, class Scalar = scalar_t<M>>
void add_terminal_value(NlpValue<Scalar>& v, const Scalar* x, const Scalar* p) noexcept {
  qp::Vec<M::nyN, Scalar> r, w;
  terminal_residual_value<M>(x, p, r.data());
  M::terminal_weights(p, w.data());
  const Scalar ls = least_squares<M::nyN>(r, w);
  v.objective += ls;
  v.least_squares += ls;
  qp::Vec<M::nhN, Scalar> h, lh, uh;
  qp::Vec<M::nshN, Scalar> zl, zu, Zl, Zu;
  terminal_constraint_value<M>(x, p, h.data());
  M::terminal_constraint_bounds(p, lh.data(), uh.data());
  M::terminal_slack_weights(p, zl.data(), zu.data(), Zl.data(), Zu.data());
  detail::add_rows<M::nhN, M::nshN>(v, h, lh, uh, M::idxshN, zl, zu, Zl, Zu);
}

}  // namespace ocpgen::nlp
