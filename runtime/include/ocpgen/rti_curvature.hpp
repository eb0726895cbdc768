#pragma once
// RtiSolver: the path constraints' curvature in the QP Hessian. The QP of an SQP iteration should
// have the Hessian of the Lagrangian (Nocedal & Wright 2006, ch. 18); Gauss-Newton keeps only
// the least-squares part J'WJ. With the QP's multiplier signs (qp/ocp_qp.hpp: lam_u'(h - uh) +
// lam_l'(lh - h)) the path rows add
//   sum_i (lam_u,i - lam_l,i) d2h_i/dz2,   z = [x; u] at a stage, z = x at node N,
// with the multipliers of the previous QP (the dual iterate); a soft row's multiplier includes its
// slack penalty (at an L1 weight when the row is beyond its limit), which is where Gauss-Newton's
// omission is largest. This is acados' exact-Hessian option restricted to the constraint term
// (Verschueren et al., "acados: a modular open-source framework for fast embedded optimal
// control", Math. Prog. Comp. 2022; the ODE's curvature pi' d2phi is not added).
//
// The sum can be indefinite (a lower-bounded convex row, such as an obstacle ball, contributes
// concave curvature: -29 in one direction of node 4's block on the aircraft's obstacle case,
// where Gauss-Newton's smallest eigenvalue is 0), and the Riccati factorisation of the QP then
// breaks down. The safeguard, in two steps, each counted in RtiStats: the QP is solved again with
// every indefinite node block projected onto the positive semidefinite matrices (its negative
// eigenvalues set to 0: acados' regularize_method PROJECT), and if that fails too, with the
// Gauss-Newton blocks. Projection is not the first attempt: a block may be indefinite where the
// QP's reduced Hessian is not, and there the exact curvature gives the fast local convergence
// this term is for.
#include <Eigen/Eigenvalues>

#include "ocpgen/rti.hpp"

namespace ocpgen {

namespace rti_detail {

// The symmetric H with its negative eigenvalues set to 0 (the nearest positive semidefinite matrix
// in the Frobenius norm); false if H had none.
template <int n>
bool project_to_semidefinite(qp::Mat<n, n>& H) noexcept {
  const Eigen::SelfAdjointEigenSolver<qp::Mat<n, n>> eig(H);
  if (eig.info() != Eigen::Success || eig.eigenvalues()(0) >= 0.0) return false;
  H = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).asDiagonal() * eig.eigenvectors().transpose();
  H = 0.5 * (H + H.transpose()).eval();
  return true;
}

}  // namespace rti_detail

// Adds the curvature to the Gauss-Newton blocks in qp_; with `project`, each node block that is
// then indefinite is projected. Returns whether any block was projected. A curvature that is not
// finite leaves the Gauss-Newton blocks (counted as a fallback).
template <OcpModel M>
bool RtiSolver<M>::add_constraint_curvature(bool project) noexcept {
  bool projected = false;
  if constexpr (HasSecondDerivatives<M>) {
    constexpr int nw = nx + nu;
    if constexpr (nh > 0) {
      qp::Mat<nw, nw> H;
      for (int k = 0; k < N; ++k) {
        const qp::Vec<nh> c = duals_.lam_ug[k] - duals_.lam_lg[k];
        if (c.isZero(0.0)) continue;
        M::stage_constraint_hessian(x_[k].data(), u_[k].data(), p_[k].data(), c.data(), H.data());
        if (!all_finite(H.data(), nw * nw)) {
          use_gauss_newton_hessian();
          ++stats_.curvature_fallbacks;
          return false;
        }
        H.template topLeftCorner<nx, nx>() += qp_.Q[k];
        H.template bottomLeftCorner<nu, nx>() += qp_.S[k];
        H.template topRightCorner<nx, nu>() += qp_.S[k].transpose();
        H.template bottomRightCorner<nu, nu>() += qp_.R[k];
        if (project && rti_detail::project_to_semidefinite(H)) projected = true;
        qp_.Q[k] = H.template topLeftCorner<nx, nx>();
        qp_.S[k] = H.template bottomLeftCorner<nu, nx>();
        qp_.R[k] = H.template bottomRightCorner<nu, nu>();
        curvature_in_qp_ = true;
      }
    }
    if constexpr (nhN > 0) {
      const qp::Vec<nhN> c = duals_.lam_ugN - duals_.lam_lgN;
      if (!c.isZero(0.0)) {
        qp::Mat<nx, nx> H;
        M::terminal_constraint_hessian(x_[N].data(), p_[N].data(), c.data(), H.data());
        if (!all_finite(H.data(), nx * nx)) {
          use_gauss_newton_hessian();
          ++stats_.curvature_fallbacks;
          return false;
        }
        H += qp_.Q[N];
        if (project && rti_detail::project_to_semidefinite(H)) projected = true;
        qp_.Q[N] = H;
        curvature_in_qp_ = true;
      }
    }
  }
  return projected;
}

// The QP's Hessian blocks back to Gauss-Newton (its gradient is the same).
template <OcpModel M>
void RtiSolver<M>::use_gauss_newton_hessian() noexcept {
  for (int k = 0; k < N; ++k) stage_cost_blocks(k);
  terminal_cost_blocks();
  curvature_in_qp_ = false;
  curvature_projected_ = false;
}

// After a failed QP: the next safer Hessian (exact curvature -> projected -> Gauss-Newton), or
// false if the QP already had Gauss-Newton's.
template <OcpModel M>
bool RtiSolver<M>::weaken_hessian() noexcept {
  if (!curvature_in_qp_) return false;
  if (!curvature_projected_) {
    use_gauss_newton_hessian();
    if (add_constraint_curvature(true)) {
      curvature_projected_ = true;
      ++stats_.curvature_projections;
      return true;
    }
  }
  use_gauss_newton_hessian();  // the projected QP failed too, or no block was indefinite
  ++stats_.curvature_fallbacks;
  return true;
}

}  // namespace ocpgen
