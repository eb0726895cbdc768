#pragma once
// The QP's Hessian beyond Gauss-Newton. The QP of an SQP iteration should have the Hessian of the
// Lagrangian (Nocedal & Wright 2006, ch. 18); Gauss-Newton keeps only the least-squares part
// J'WJ. HessianMode names what is added to it:
// - constraint_curvature: with the QP's multiplier signs (qp/ocp_qp.hpp: lam_u'(h - uh) +
//   lam_l'(lh - h)) the path rows add sum_i (lam_u,i - lam_l,i) d2h_i/dz2, z = [x; u] at a stage,
//   z = x at node N, with the iterate's multipliers; a soft row's multiplier includes its slack
//   penalty, which is where Gauss-Newton's omission is largest. This is acados' exact-Hessian
//   option restricted to the constraint term (Verschueren et al., Math. Prog. Comp. 2022).
// - exact: the rest of the Lagrangian's Hessian too, the residuals' second derivatives and the
//   dynamics' d2(pi' Phi)/dz2 (model_curvature.hpp).
// Both need the model's second derivatives (HasSecondDerivatives); without them the mode is
// Gauss-Newton's. The sum can be indefinite; regularisation.hpp is the safeguard.
#include <cstdint>

#include "ocpgen/linalg/all_finite.hpp"
#include "ocpgen/linalg/semidefinite_projection.hpp"
#include "ocpgen/model.hpp"
#include "ocpgen/qp/ocp_qp.hpp"

namespace ocpgen::nlp {

enum class HessianMode : std::uint8_t { gauss_newton, constraint_curvature, exact };

// The mode a model can have.
template <OcpModel M>
constexpr HessianMode effective(HessianMode mode) noexcept {
  return HasSecondDerivatives<M> ? mode : HessianMode::gauss_newton;
}

// Whether node blocks made indefinite by the curvature are projected onto the positive
// semidefinite matrices (negative eigenvalues set to 0: acados' regularize_method PROJECT).
enum class Projection : std::uint8_t { none, indefinite_blocks };

struct CurvatureAdded {
  bool added = false;      // some node block changed
  bool projected = false;  // some node block was projected
  bool finite = true;      // false: a curvature was not finite (the blocks are then partly changed)
};

namespace detail {

// H (the node's curvature) += [Q S'; S R]; projected if asked; written back to the blocks.
template <int nx, int nu, class Qm, class Sm, class Rm>
bool add_to_stage_blocks(qp::Mat<nx + nu, nx + nu>& H, Qm& Q, Sm& S, Rm& R, Projection projection) noexcept {
  H.template topLeftCorner<nx, nx>() += Q.full();
  H.template bottomLeftCorner<nu, nx>() += S;
  H.template topRightCorner<nx, nu>() += S.transpose();
  H.template bottomRightCorner<nu, nu>() += R;
  const bool projected = projection == Projection::indefinite_blocks && linalg::project_to_semidefinite(H);
  Q = H.template topLeftCorner<nx, nx>();
  S = H.template bottomLeftCorner<nu, nx>();
  R = H.template bottomRightCorner<nu, nu>();
  return projected;
}

}  // namespace detail

// Adds the path rows' curvature at the iterate (x, u, p) with its multipliers to the QP's node
// blocks. Nodes whose rows all have zero multipliers are left alone.
template <OcpModel M, class Qp, class Sol, class X, class U, class P>
CurvatureAdded add_constraint_curvature(Qp& qp, const Sol& duals, const X& x, const U& u, const P& p,
                                        Projection projection) noexcept {
  constexpr int N = M::N, nx = M::nx, nu = M::nu, nw = nx + nu, nh = M::nh, nhN = M::nhN;
  CurvatureAdded out;
  if constexpr (HasSecondDerivatives<M>) {
    if constexpr (nh > 0) {
      qp::Mat<nw, nw> H;
      for (int k = 0; k < N; ++k) {
        const qp::Vec<nh> c = duals.lam_ug[k] - duals.lam_lg[k];
        if (c.isZero(0.0)) continue;
        M::stage_constraint_hessian(x[k].data(), u[k].data(), p[k].data(), c.data(), H.data());
        if (!all_finite(H.data(), nw * nw)) return {out.added, out.projected, false};
        if (detail::add_to_stage_blocks<nx, nu>(H, qp.Q[k], qp.S[k], qp.R[k], projection)) out.projected = true;
        out.added = true;
      }
    }
    if constexpr (nhN > 0) {
      const qp::Vec<nhN> c = duals.lam_ugN - duals.lam_lgN;
      if (!c.isZero(0.0)) {
        qp::Mat<nx, nx> H;
        M::terminal_constraint_hessian(x[N].data(), p[N].data(), c.data(), H.data());
        if (!all_finite(H.data(), nx * nx)) return {out.added, out.projected, false};
        H += qp.Q[N].full();
        if (projection == Projection::indefinite_blocks && linalg::project_to_semidefinite(H)) out.projected = true;
        qp.Q[N] = H;
        out.added = true;
      }
    }
  }
  return out;
}

}  // namespace ocpgen::nlp
