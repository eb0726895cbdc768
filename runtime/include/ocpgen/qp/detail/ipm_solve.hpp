#pragma once
// RiccatiIpm::solve: the Mehrotra predictor-corrector loop.
#include <algorithm>

#include "ocpgen/qp/riccati_ipm_class.hpp"

namespace ocpgen::qp {

template <Dims dm>
bool RiccatiIpm<dm>::converged() const noexcept {
  return stats_.res_stat <= options_.tol_stat * stats_.stat_scale &&
         stats_.res_eq <= options_.tol_eq && stats_.res_ineq <= options_.tol_ineq &&
         stats_.res_comp <= options_.tol_comp;
}

// Every stage's inequalities linearised for the centring target sigma_mu.
template <Dims dm>
void RiccatiIpm<dm>::linearise(const OcpQp<dm>& qp, Scalar sigma_mu, bool corrector) noexcept {
  sigma_mu_ = sigma_mu;
  corrector_ = corrector;
  for (int k = 0; k < N; ++k) ineq_[k].linearise(sigma_mu, corrector, slack_weights(qp, k));
  ineqN_.linearise(sigma_mu, corrector, terminal_slack_weights(qp));
}

// One iteration from the linearisation point of evaluate_residuals: the affine-scaling predictor,
// Mehrotra's centring-corrector through the same factorisation (each refined through it,
// ipm_refinement.hpp), the step. False on a numerical failure (no step taken).
template <Dims dm>
bool RiccatiIpm<dm>::predictor_corrector(const OcpQp<dm>& qp) noexcept {
  linearise(qp, 0.0, false);
  if (!factorise(qp)) return false;
  solve_newton(qp);
  refine_newton(qp);
  if (!step_finite()) return false;
  const Scalar mu = stats_.mu;
  const Scalar alpha_aff = std::min(Scalar(1), max_step());
  const Scalar mu_aff = n_ineq_ > 0 ? complementarity_after(alpha_aff) / n_ineq_ : Scalar(0);
  const Scalar ratio = mu > 0 ? mu_aff / mu : Scalar(0);
  // Mehrotra's centring, with a floor (centring_floor tol_comp): driving mu far below tol_comp only
  // makes lam / t explode (ill-conditioned Riccati factors) while the stationarity residual has
  // nothing left to gain.
  const Scalar floor = Scalar(options_.centring_floor) * Scalar(options_.tol_comp);
  const Scalar sigma_mu = std::max(std::clamp(ratio * ratio * ratio, Scalar(0), Scalar(1)) * mu, floor);
  linearise(qp, sigma_mu, true);
  solve_newton(qp);
  refine_newton(qp);
  if (!step_finite()) return false;
  const Scalar tau = options_.fraction_to_boundary;
  take_step(std::min(Scalar(1), std::max(tau, 1 - mu) * max_step()));
  return true;
}

template <Dims dm>
Status RiccatiIpm<dm>::solve(const OcpQp<dm>& qp, OcpQpSolution<dm>& sol) noexcept {
  stats_ = IpmStats{};
  auto fail = [&](Status s) {
    make_safe(qp, sol);
    stats_.status = s;
    return s;
  };
  clear_workspace();
  if (!data_finite(qp)) return fail(Status::nonfinite_input);
  if (!load(qp)) return fail(Status::infeasible);
  if (options_.warm_start) make_safe(qp, sol);
  start(qp, sol);
  Status status = Status::max_iterations;
  for (int it = 0;; ++it) {
    evaluate_residuals(qp);
    stats_.iterations = it;
    if (converged()) {
      status = Status::success;
      break;
    }
    if (infeasibility_certified(qp)) {
      status = Status::infeasible;
      break;
    }
    if (it >= options_.max_iterations) break;
    if (!predictor_corrector(qp)) {
      status = Status::numerical_failure;
      break;
    }
    Scalar dual = ineqN_.dual_max();
    for (const auto& in : ineq_) dual = std::max(dual, in.dual_max());
    if (dual > Scalar(options_.infeasibility_dual_bound)) {
      evaluate_residuals(qp);
      stats_.iterations = it + 1;
      status = Status::infeasible;
      break;
    }
  }
  export_solution(qp, sol);
  stats_.status = status;
  return status;
}

}  // namespace ocpgen::qp
