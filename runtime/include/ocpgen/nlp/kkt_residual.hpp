#pragma once
// The first-order optimality conditions of the multiple-shooting NLP at a linearisation point. In
// the step formulation the NLP's KKT conditions at the iterate are the QP's at the zero step (the
// Hessian term vanishes), evaluated with the iterate's multipliers and slacks, plus the
// initial-value embedding x0 = x_0: the QP's residual component (qp/ocp_qp_residual.hpp, as
// HPIPM's ocp_qp_res) at that point.
#include "ocpgen/qp/ocp_qp.hpp"
#include "ocpgen/qp/ocp_qp_residual.hpp"

namespace ocpgen::nlp {

// Max norm for the QP q linearised at the iterate (x_0 its first state) with its multipliers d,
// for the measured state x0, which is written into q as the QP's embedding. The zero-step point is
// a copy of d on the stack (the QP solution's size).
template <class Qp, class Sol, class Scalar>
double kkt_residual(Qp& q, const Sol& d, const Scalar* x0, const Scalar* x_0) noexcept {
  for (int i = 0; i < Qp::dims.nx; ++i) q.x0(i) = x0[i] - x_0[i];
  Sol zero_step = d;
  for (auto& v : zero_step.x) v.setZero();
  for (auto& v : zero_step.u) v.setZero();
  return qp::ocp_qp_residual(q, zero_step).max();
}

}  // namespace ocpgen::nlp
