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
// control", Math. Prog. Comp. 2022; the ODE's curvature pi' d2phi is not added here).
//
// The sum can be indefinite (a lower-bounded convex row, such as an obstacle ball, contributes
// concave curvature: -29 in one direction of node 4's block on the aircraft's obstacle case,
// where Gauss-Newton's smallest eigenvalue is 0), and the Riccati factorisation of the QP then
// breaks down. The safeguard, in two steps, each counted in RtiStats: the QP is solved again with
// every indefinite node block projected onto the positive semidefinite matrices (its negative
// eigenvalues set to 0: acados' regularize_method PROJECT; heap-free, by Jacobi rotations:
// linalg/semidefinite_projection.hpp), and if that fails too, with the Gauss-Newton blocks.
// Projection is not the first attempt: a block may be indefinite where the QP's reduced Hessian
// is not, and there the exact curvature gives the fast local convergence this term is for.
//
// sqp() can also have the rest of the Lagrangian's Hessian (RtiOptions::sqp_exact_hessian:
// the residuals' and the dynamics' second derivatives, add_model_curvature below), on the
// collocation map settled to convergence (integrate_settled), which its merit then evaluates too.
#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>

#include "ocpgen/linalg/semidefinite_projection.hpp"
#include "ocpgen/rti.hpp"

namespace ocpgen {

namespace rti_detail {

// One shooting interval as a function of (x, u, p) alone: a collocation call runs a fixed number
// of simplified Newton iterations from the interval's warm start, so its x_next depends on the
// call history; repeating the call until x_next settles solves the collocation equations (as the
// reference's converged_integration.hpp does for Ipopt). sqp() evaluates its merit and its
// curvature on this map (rti_sqp.hpp). A call that fails from its warm start drops it, so the
// settling is tried once more from a cold start. An explicit integrator needs one call.
template <OcpModel M>
Status integrate_settled(Integrator<M>& integrator, typename Integrator<M>::WarmStart& warm, const double* x,
                         const double* u, const double* p, double* x_next) noexcept {
  if constexpr (M::integrator == IntegratorKind::explicit_rk4) {
    return integrator.integrate(warm, x, u, p, x_next, nullptr, nullptr);
  } else {
    constexpr int max_calls = 50;
    constexpr double relative_change = 1e-13;
    const auto settle = [&]() noexcept {
      std::array<double, M::nx> previous{};
      for (int call = 0; call < max_calls; ++call) {
        const Status s = integrator.integrate(warm, x, u, p, x_next, nullptr, nullptr);
        if (s != Status::success) return s;
        double change = 0.0, size = 1.0;
        for (int i = 0; i < M::nx; ++i) {
          change = std::max(change, std::abs(x_next[i] - previous[i]));
          size = std::max(size, std::abs(x_next[i]));
          previous[i] = x_next[i];
        }
        if (call > 0 && change <= relative_change * size) return Status::success;
      }
      return Status::max_iterations;
    };
    const Status s = settle();
    return s == Status::numerical_failure ? settle() : s;
  }
}

// Whether sqp() runs on the settled map (RtiOptions::sqp_settle_integration, implied by the
// Lagrangian Hessian), and one interval integrated the way it says.
template <OcpModel M>
bool settles(const RtiOptions& o) noexcept {
  return o.sqp_settle_integration || (o.sqp_exact_hessian && HasSecondDerivatives<M>);
}

template <OcpModel M>
Status integrate_for_sqp(Integrator<M>& integrator, typename Integrator<M>::WarmStart& warm, const double* x,
                         const double* u, const double* p, double* x_next, const RtiOptions& o) noexcept {
  return settles<M>(o) ? integrate_settled<M>(integrator, warm, x, u, p, x_next)
                       : integrator.integrate(warm, x, u, p, x_next, nullptr, nullptr);
}

// H = d2(pi' Phi)/dz2 at z = (x, u), Phi the settled interval map, by central differences of its
// sensitivities: column j is ([A B](z + h_j e_j) - [A B](z - h_j e_j))' pi / (2 h_j), symmetrised,
// h_j = 6e-6 max(1, |z_j|) (the cube root of the machine epsilon: truncation h^2 against the
// rounding of the differenced sensitivities, ~1e-13 / h). Each point is settled from a copy of
// the interval's warm start, so the iterate's own is not moved. False if an integration fails.
template <OcpModel M>
bool dynamics_curvature(Integrator<M>& integrator, const typename Integrator<M>::WarmStart& warm, const double* x,
                        const double* u, const double* p, const qp::Vec<M::nx>& pi,
                        qp::Mat<M::nx + M::nu, M::nx + M::nu>& H) noexcept {
  constexpr int nx = M::nx, nw = M::nx + M::nu;
  std::array<double, nw> z{};
  std::copy(x, x + nx, z.begin());
  std::copy(u, u + M::nu, z.begin() + nx);
  std::array<double, nx> x_next{};
  qp::Mat<nx, nx> A;
  qp::Mat<nx, M::nu> B;
  H.setZero();
  for (int j = 0; j < nw; ++j) {
    const double h = 6e-6 * std::max(1.0, std::abs(z[j]));
    for (const double side : {1.0, -1.0}) {
      std::array<double, nw> zj = z;
      zj[j] += side * h;
      typename Integrator<M>::WarmStart w = warm;
      if (integrate_settled<M>(integrator, w, zj.data(), zj.data() + nx, p, x_next.data()) != Status::success ||
          integrator.integrate(w, zj.data(), zj.data() + nx, p, x_next.data(), A.data(), B.data()) != Status::success)
        return false;
      H.col(j).template head<nx>() += (side / (2.0 * h)) * (A.transpose() * pi);
      H.col(j).template tail<M::nu>() += (side / (2.0 * h)) * (B.transpose() * pi);
    }
  }
  H = 0.5 * (H + H.transpose()).eval();
  return true;
}

// RtiOptions::sqp_exact_hessian: adds to the node blocks of `qp` the terms of the Lagrangian's
// Hessian that Gauss-Newton and the path rows' curvature leave out: the residuals' second
// derivatives sum_i w_i r_i d2r_i/dz2 (the generated *_residual_hessian with c = w .* r) and the
// dynamics' d2(pi_k' Phi_k)/dz2 (differenced, above) with the dual iterate's pi_k (qp/ocp_qp.hpp:
// the Lagrangian has + pi_k' (Phi_k - x_{k+1})). The dynamics term is the one that matters on the
// aircraft's obstacle case: the obstacle's L1 weight 1e4 flows into the costates, and without the
// term the Gauss-Newton iteration at Ipopt's optimum expands every step by 2.1 (docs/reference.md).
// False if an integration fails or a term is not finite (the blocks are then partly changed).
template <OcpModel M, class Qp, class Duals, class Warm, class X, class U, class P>
bool add_model_curvature(Qp& qp, const Duals& duals, Integrator<M>& integrator, const Warm& warm, const X& x,
                         const U& u, const P& p) noexcept {
  if constexpr (HasSecondDerivatives<M>) {
    constexpr int nx = M::nx, nu = M::nu, nw = nx + nu;
    qp::Vec<M::ny> r, w, c;
    qp::Mat<M::ny, nx> Jrx;
    qp::Mat<M::ny, nu> Jru;
    qp::Mat<nw, nw> H, Hr;
    for (int k = 0; k < M::N; ++k) {
      M::stage_residual(x[k].data(), u[k].data(), p[k].data(), r.data(), Jrx.data(), Jru.data());
      M::stage_weights(p[k].data(), w.data());
      c = (w.array() * r.array()).matrix();
      M::stage_residual_hessian(x[k].data(), u[k].data(), p[k].data(), c.data(), Hr.data());
      if (!dynamics_curvature<M>(integrator, warm[k], x[k].data(), u[k].data(), p[k].data(), duals.pi[k], H))
        return false;
      H += Hr;
      if (!all_finite(H.data(), nw * nw)) return false;
      qp.Q[k] += H.template topLeftCorner<nx, nx>();
      qp.S[k] += H.template bottomLeftCorner<nu, nx>();
      qp.R[k] += H.template bottomRightCorner<nu, nu>();
    }
    qp::Vec<M::nyN> rN, wN, cN;
    qp::Mat<M::nyN, nx> JrN;
    qp::Mat<nx, nx> HN;
    M::terminal_residual(x[M::N].data(), p[M::N].data(), rN.data(), JrN.data());
    M::terminal_weights(p[M::N].data(), wN.data());
    cN = (wN.array() * rN.array()).matrix();
    M::terminal_residual_hessian(x[M::N].data(), p[M::N].data(), cN.data(), HN.data());
    if (!all_finite(HN.data(), nx * nx)) return false;
    qp.Q[M::N] += HN;
    return true;
  } else {
    return false;
  }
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
        if (project && linalg::project_to_semidefinite(H)) projected = true;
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
        if (project && linalg::project_to_semidefinite(H)) projected = true;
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
