#pragma once
// The Hessian safeguard: a QP whose Hessian holds curvature (hessian.hpp) can be indefinite (a
// lower-bounded convex row, such as an obstacle ball, contributes concave curvature: -29 in one
// direction of node 4's block on the aircraft's obstacle case, where Gauss-Newton's smallest
// eigenvalue is 0), and the Riccati factorisation then breaks down. After a failed QP the ladder
// steps to the next safer Hessian: exact curvature -> every indefinite node block projected
// (linalg/semidefinite_projection.hpp, heap-free Jacobi rotations) -> Gauss-Newton. Projection is
// not the first attempt: a block may be indefinite where the QP's reduced Hessian is not, and
// there the exact curvature gives the fast local convergence it is added for.
//
// Nlp is nlp::OcpNlp<M> (ocp_nlp.hpp): its QP, iterate, state and workspace.
#include "ocpgen/nlp/hessian.hpp"
#include "ocpgen/nlp/linearisation.hpp"
#include "ocpgen/nlp/state.hpp"

namespace ocpgen::nlp {

// The QP's Hessian blocks back to Gauss-Newton (its gradient is the same).
template <class Nlp>
void use_gauss_newton_hessian(Nlp& nlp, double regularisation) noexcept {
  using M = typename Nlp::Model;
  auto& it = nlp.iterate;
  for (int k = 0; k < M::N; ++k) {
    stage_cost_blocks<M>(nlp.qp, k, it.x[k].data(), it.u[k].data(), it.p[k].data(), regularisation, nlp.workspace.jacobian);
  }
  terminal_cost_blocks<M>(nlp.qp, it.x[M::N].data(), it.p[M::N].data(), regularisation, nlp.workspace.jacobian);
  nlp.state.qp = QpState::gauss_newton;
}

// The path rows' curvature into the QP at the iterate; a curvature that is not finite leaves the
// Gauss-Newton blocks (counted as a fallback). Returns whether a block was projected.
template <class Nlp>
bool add_curvature(Nlp& nlp, Projection projection, double regularisation, QpCounters& counters) noexcept {
  using M = typename Nlp::Model;
  auto& it = nlp.iterate;
  const CurvatureAdded c = add_constraint_curvature<M>(nlp.qp, it.multipliers, it.x, it.u, it.p, projection);
  if (!c.finite) {
    use_gauss_newton_hessian(nlp, regularisation);
    ++counters.curvature_fallbacks;
    return false;
  }
  if (c.added) nlp.state.qp = QpState::curvature;
  return c.projected;
}

// After a failed QP: the next safer Hessian, or false if the QP already had Gauss-Newton's.
template <class Nlp>
bool weaken_hessian(Nlp& nlp, double regularisation, QpCounters& counters) noexcept {
  if (!nlp.state.curvature_in_qp()) return false;
  if (nlp.state.qp != QpState::curvature_projected) {
    use_gauss_newton_hessian(nlp, regularisation);
    if (add_curvature(nlp, Projection::indefinite_blocks, regularisation, counters)) {
      nlp.state.qp = QpState::curvature_projected;
      ++counters.curvature_projections;
      return true;
    }
  }
  use_gauss_newton_hessian(nlp, regularisation);  // the projected QP failed too, or no block was indefinite
  ++counters.curvature_fallbacks;
  return true;
}

}  // namespace ocpgen::nlp
