#pragma once
// The SQP's globalisation: the exact L1 penalty merit function
//   phi(w) = f(w) + sum soft penalties(w) + nu * (L1 norm of the violated hard constraints)
// with the slacks eliminated at their optimal values (nlp/evaluation.hpp), and the QP model's
// predicted change D = m(d) - m(0) - nu * infeasibility(w) in place of the directional derivative
// in the Armijo condition phi(w + alpha d) <= phi(w) + eta alpha D (Nocedal & Wright 2006,
// sec. 18.3); nu >= 1.1 max |multiplier| keeps phi exact (Han 1977). D is the exact model change
// at the step, not the QP solver's objective: an interior-point solution's objective is off by
// about its complementarity, which near the solution is larger than D and of either sign.
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "ocpgen/integrators/integrator.hpp"
#include "ocpgen/integrators/settled.hpp"
#include "ocpgen/model.hpp"
#include "ocpgen/nlp/evaluation.hpp"
#include "ocpgen/qp/ocp_qp.hpp"

namespace ocpgen::sqp {

// A change of the merit below this fraction of |phi| is rounding: phi sums a few thousand terms
// (in float the same multiple of its epsilon, 1e-12 being about 4500 of double's).
template <class Scalar>
inline constexpr Scalar merit_resolution = std::is_same_v<Scalar, float> ? Scalar(5e-4) : Scalar(1e-12);

// One interval integrated the way the SQP's NLP says: settled, or the RTI's one warm-started call.
template <OcpModel M>
Status integrate_interval(Integrator<M>& integrator, typename Integrator<M>::WarmStart& warm, const scalar_t<M>* x,
                          const scalar_t<M>* u, const scalar_t<M>* p, scalar_t<M>* x_next, bool settle) noexcept {
  return settle ? integrate_settled<M>(integrator, warm, x, u, p, x_next)
                : integrator.integrate(warm, x, u, p, x_next, nullptr, nullptr);
}

// phi at (x, u) of the NLP `nlp` (its parameters, integrators and warm starts); ok = false if an
// integration failed.
template <class Nlp, class X, class U, class State>
typename Nlp::Scalar merit(Nlp& nlp, const X& x, const U& u, const State& x0, typename Nlp::Scalar penalty, bool settle,
                           bool& ok) noexcept {
  using M = typename Nlp::Model;
  using Scalar = scalar_t<M>;
  constexpr int N = M::N, nx = M::nx;
  const auto& p = nlp.iterate.p;
  nlp::NlpValue<Scalar> v;
  for (int i = 0; i < nx; ++i) v.infeasibility += std::abs(x0[i] - x[0][i]);
  State x_end;
  for (int k = 0; k < N; ++k) {
    if (integrate_interval<M>(nlp.integrator, nlp.warm[k], x[k].data(), u[k].data(), p[k].data(), x_end.data(),
                              settle) != Status::success) {
      ok = false;
      return std::numeric_limits<Scalar>::infinity();
    }
    for (int i = 0; i < nx; ++i) v.infeasibility += std::abs(x_end[i] - x[k + 1][i]);
    nlp::add_stage_value<M>(v, x[k].data(), u[k].data(), p[k].data());
  }
  for (int k = 1; k <= N; ++k) nlp::add_state_box_value<M>(v, x[k].data(), p[k].data());
  nlp::add_terminal_value<M>(v, x[N].data(), p[N].data());
  const Scalar value = v.objective + penalty * v.infeasibility;
  ok = ok && std::isfinite(value);
  return value;
}

// The QP model at the step d with the soft rows' slacks at their optimal values: the quadratic
// cost plus the slack penalties of the linearised soft rows (the m(d) of the Armijo test).
template <class Qp, class Sol>
typename Qp::Scalar model_at_step(const Qp& q, const Sol& d) noexcept {
  constexpr auto dm = Qp::dims;
  using Scalar = typename Qp::Scalar;
  constexpr Scalar half = 0.5;
  Scalar m = 0;
  for (int k = 0; k < dm.N; ++k) {
    const auto& dx = d.x[k];
    const auto& du = d.u[k];
    m += half * dx.dot(q.Q[k] * dx) + du.dot(q.S[k] * dx) + half * du.dot(q.R[k] * du) + q.q[k].dot(dx) +
         q.r[k].dot(du);
    if constexpr (dm.ns > 0) {
      const qp::Vec<dm.ng, Scalar> g = q.C[k] * dx + q.D[k] * du;
      for (int j = 0; j < dm.ns; ++j) {
        const int i = q.idxs[k](j);
        m += nlp::soft_penalty(g(i), q.lg[k](i), q.ug[k](i), q.zl[k](j), q.zu[k](j), q.Zl[k](j), q.Zu[k](j));
      }
    }
  }
  const auto& dxN = d.x[dm.N];
  m += half * dxN.dot(q.Q[dm.N] * dxN) + q.q[dm.N].dot(dxN);
  if constexpr (dm.nsN > 0) {
    const qp::Vec<dm.ngN, Scalar> g = q.CN * dxN;
    for (int j = 0; j < dm.nsN; ++j) {
      const int i = q.idxsN(j);
      m += nlp::soft_penalty(g(i), q.lgN(i), q.ugN(i), q.zlN(j), q.zuN(j), q.ZlN(j), q.ZuN(j));
    }
  }
  return m;
}

// L1 norm of the hard-constraint violation at the linearisation point, from the QP data (the
// zero step): dynamics defects, x0 - x_0, hard rows and boxes.
template <class Qp>
typename Qp::Scalar infeasibility_at_linearisation(const Qp& q) noexcept {
  constexpr auto dm = Qp::dims;
  using Scalar = typename Qp::Scalar;
  Scalar v = q.x0.template lpNorm<1>();
  for (int k = 0; k < dm.N; ++k) {
    v += q.b[k].template lpNorm<1>();
    for (int i = 0; i < dm.ng; ++i) {
      if (nlp::soft_slot(q.idxs[k], i) < 0) v += nlp::violation(Scalar(0), q.lg[k](i), q.ug[k](i));
    }
    for (int i = 0; i < dm.nbu; ++i) v += nlp::violation(Scalar(0), q.lbu[k](i), q.ubu[k](i));
  }
  for (int k = 1; k <= dm.N; ++k) {
    for (int i = 0; i < dm.nbx; ++i) v += nlp::violation(Scalar(0), q.lbx[k](i), q.ubx[k](i));
  }
  for (int i = 0; i < dm.ngN; ++i) {
    if (nlp::soft_slot(q.idxsN, i) < 0) v += nlp::violation(Scalar(0), q.lgN(i), q.ugN(i));
  }
  return v;
}

// The QP model's value at the zero step: only the soft rows' optimal slack penalties remain.
template <class Qp>
typename Qp::Scalar soft_penalty_at_linearisation(const Qp& q) noexcept {
  constexpr auto dm = Qp::dims;
  using Scalar = typename Qp::Scalar;
  Scalar v = 0;
  for (int k = 0; k < dm.N; ++k) {
    for (int j = 0; j < dm.ns; ++j) {
      const int i = q.idxs[k](j);
      v += nlp::soft_penalty(Scalar(0), q.lg[k](i), q.ug[k](i), q.zl[k](j), q.zu[k](j), q.Zl[k](j), q.Zu[k](j));
    }
  }
  for (int j = 0; j < dm.nsN; ++j) {
    const int i = q.idxsN(j);
    v += nlp::soft_penalty(Scalar(0), q.lgN(i), q.ugN(i), q.zlN(j), q.zuN(j), q.ZlN(j), q.ZuN(j));
  }
  return v;
}

// The largest |multiplier| of a QP solution (the exact penalty's lower bound).
template <class Sol>
typename Sol::Scalar max_multiplier(const Sol& d) noexcept {
  typename Sol::Scalar m = 0;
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
  if (d.lam_lgN.size() > 0) m = std::max({m, d.lam_lgN.cwiseAbs().maxCoeff(), d.lam_ugN.cwiseAbs().maxCoeff()});
  return m;
}

}  // namespace ocpgen::sqp
