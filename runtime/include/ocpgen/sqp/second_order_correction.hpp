#pragma once
// The SQP's remedy for the Maratos effect (Nocedal & Wright 2006, sec. 15.6 and Algorithm 18.3):
// when the full step d fails the Armijo test, the QP is solved once more with every nonlinear row
// (continuity, path rows) shifted by its second-order error at the trial point,
// c(w + d) - c(w) - J d, and the corrected full step is tried with the same predicted decrease
// before backtracking along d.
#include "ocpgen/model.hpp"
#include "ocpgen/nlp/evaluation.hpp"
#include "ocpgen/qp/ocp_qp.hpp"
#include "ocpgen/sqp/merit.hpp"

namespace ocpgen::sqp {

// The QP of `nlp` with its rows shifted by their second-order error at (x, u) = w + d, d the QP's
// solution: b_k += c_k(w + d) - (b_k + A_k dx_k + B_k du_k - dx_{k+1}), and the path rows'
// bounds by h(w + d) - (h(w) + C dx + D du). The next linearisation rebuilds the QP. False if an
// integration fails.
template <class Nlp, class X, class U>
bool shift_qp_by_second_order_error(Nlp& nlp, const X& x, const U& u, bool settle) noexcept {
  using M = typename Nlp::Model;
  using Scalar = scalar_t<M>;
  constexpr int N = M::N, nx = M::nx, nh = M::nh, nhN = M::nhN;
  auto& q = nlp.qp;
  const auto& d = nlp.qp_solution;
  const auto& p = nlp.iterate.p;
  std::array<Scalar, nx> x_end;
  qp::Vec<nh, Scalar> h;
  for (int k = 0; k < N; ++k) {
    if (integrate_interval<M>(nlp.integrator, nlp.warm[k], x[k].data(), u[k].data(), p[k].data(), x_end.data(),
                              settle) != Status::success)
      return false;
    const qp::Vec<nx, Scalar> linear = q.b[k] + q.A[k] * d.x[k] + q.B[k] * d.u[k] - d.x[k + 1];
    for (int i = 0; i < nx; ++i) q.b[k](i) += x_end[i] - x[k + 1][i] - linear(i);
    nlp::stage_constraint_value<M>(x[k].data(), u[k].data(), p[k].data(), h.data());
    const qp::Vec<nh, Scalar> moved = q.C[k] * d.x[k] + q.D[k] * d.u[k];
    for (int i = 0; i < nh; ++i) {
      const Scalar shift = h(i) - nlp.h[k][i] - moved(i);
      q.lg[k](i) -= shift;
      q.ug[k](i) -= shift;
    }
  }
  qp::Vec<nhN, Scalar> hN;
  nlp::terminal_constraint_value<M>(x[N].data(), p[N].data(), hN.data());
  const qp::Vec<nhN, Scalar> movedN = q.CN * d.x[N];
  for (int i = 0; i < nhN; ++i) {
    const Scalar shift = hN(i) - nlp.hN[i] - movedN(i);
    q.lgN(i) -= shift;
    q.ugN(i) -= shift;
  }
  return true;
}

}  // namespace ocpgen::sqp
