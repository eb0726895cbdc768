#pragma once
// ocpgen::SqpSolver<M>: full SQP on the NLP layer (nlp/ocp_nlp.hpp), from the iterate it is given
// to a KKT tolerance: each iteration linearises, solves the QP (with the Hessian SqpOptions names)
// and takes a step of length alpha found by backtracking on the exact L1 penalty merit function
// (merit.hpp), with one second-order correction of a rejected full step first
// (second_order_correction.hpp). The solver holds only its options and statistics: it works on
// an NLP owned elsewhere, such as an RtiSolver's (rti.nlp()), so both iterate on one point
// without a second copy of the big objects; its trial point is the NLP's workspace (ocp_nlp.hpp).
//
// Optionally (SqpOptions::settle_integration, implied by the exact Hessian) the NLP is the one
// with the exact collocation map: before each linearisation, and in every merit evaluation, each
// interval's integration is repeated until x_next settles. With one warm-started call, as the RTI
// makes, the aircraft's defects were off by ~1e-8 (L1) after a trial step of 1e-3, and the L1
// penalty (1.1e4 on the obstacle case) turned that into merit changes of ~5e-4 against predicted
// decreases of 2e-7: the line search saw noise (measured, docs/reference.md).
#include <algorithm>
#include <cmath>

#include "ocpgen/linalg/all_finite.hpp"
#include "ocpgen/integrators/settled.hpp"
#include "ocpgen/model.hpp"
#include "ocpgen/nlp/hessian.hpp"
#include "ocpgen/nlp/model_curvature.hpp"
#include "ocpgen/nlp/ocp_nlp.hpp"
#include "ocpgen/nlp/regularisation.hpp"
#include "ocpgen/sqp/merit.hpp"
#include "ocpgen/sqp/second_order_correction.hpp"
#include "ocpgen/sqp/sqp_options.hpp"

namespace ocpgen {

template <OcpModel M>
class SqpSolver {
 public:
  using Model = M;
  using Nlp = nlp::OcpNlp<M>;
  using Scalar = scalar_t<M>;
  using State = typename Nlp::State;

  SqpOptions& options() noexcept { return options_; }
  const SqpOptions& options() const noexcept { return options_; }
  const SqpStats& stats() const noexcept { return stats_; }

  // Iterates on nlp's iterate for the measured state x0. On a failure the last accepted iterate
  // is kept.
  Status solve(Nlp& nlp, const State& x0) noexcept;

 private:
  struct QpTolerances {
    qp::IpmOptions tight, user;
  };
  // phi(w + alpha d) <= phi(w) + eta alpha min(D, 0)
  struct Armijo {
    Scalar phi0, predicted, eta;
    bool holds(Scalar alpha, Scalar phi) const noexcept { return phi <= phi0 + eta * alpha * std::min(predicted, Scalar(0)); }
  };

  // The QP counters of one call (the statistics keep the ladder's).
  using Counters = nlp::QpCounters;

  Status iterate(Nlp& nlp, const State& x0, const QpTolerances& tol, double start, Counters& c) noexcept;
  Status linearise(Nlp& nlp, Counters& c) noexcept;
  Status take_step(Nlp& nlp, const State& x0, const QpTolerances& tol, Scalar& penalty, Counters& c) noexcept;
  Scalar line_search(Nlp& nlp, const State& x0, const QpTolerances& tol, Scalar penalty, Counters& c) noexcept;
  bool corrected_step(Nlp& nlp, const State& x0, const QpTolerances& tol, Scalar penalty, const Armijo& armijo,
                      Counters& c) noexcept;
  Scalar merit_along_step(Nlp& nlp, const State& x0, Scalar penalty, Scalar alpha, bool& ok) noexcept;
  Status solve_qp(Nlp& nlp, const State& x0, const QpTolerances& tol, Counters& c) noexcept;
  qp::IpmOptions tightened(const qp::IpmOptions& user) const noexcept;
  bool exact() const noexcept { return nlp::effective<M>(options_.hessian) == nlp::HessianMode::exact; }
  bool settle() const noexcept { return options_.settle_integration || exact(); }
  bool usable(Status s) const noexcept { return Nlp::usable(s, options_.accept_capped_qp); }
  double now() const noexcept { return options_.clock != nullptr ? options_.clock() : 0.0; }
  Status finish(Nlp& nlp, Status s) noexcept;

  SqpOptions options_ = SqpOptions::defaults<Scalar>();
  SqpStats stats_;
};

template <OcpModel M>
Status SqpSolver<M>::solve(Nlp& nlp, const State& x0) noexcept {
  const double start = now();
  stats_.iterations = 0;
  stats_.second_order_corrections = 0;
  stats_.curvature_steps = 0;
  stats_.curvature_projections = 0;
  stats_.curvature_fallbacks = 0;
  if (!all_finite(x0.data(), M::nx)) return finish(nlp, Status::nonfinite_input);
  // A QP that fails at the tight tolerances is solved again at the user's (measured: the
  // aircraft U-turn's QPs stop with numerical_failure at 1e-10).
  const QpTolerances tol{tightened(nlp.ipm.options()), nlp.ipm.options()};
  Counters c;
  const Status s = iterate(nlp, x0, tol, start, c);
  nlp.ipm.options() = tol.user;
  stats_.curvature_projections = static_cast<int>(c.curvature_projections);
  stats_.curvature_fallbacks = static_cast<int>(c.curvature_fallbacks);
  stats_.time = options_.clock != nullptr ? options_.clock() - start : 0.0;
  return finish(nlp, s);
}

// The iterations until the KKT tolerance, the iteration cap, the time budget or a failure.
template <OcpModel M>
Status SqpSolver<M>::iterate(Nlp& nlp, const State& x0, const QpTolerances& tol, double start, Counters& c) noexcept {
  Scalar penalty = 0;
  for (;;) {
    Status s = linearise(nlp, c);
    if (s != Status::success) return s;
    stats_.kkt_residual = nlp.kkt_residual(x0);
    if (stats_.kkt_residual <= options_.tolerance) return s;
    if (stats_.iterations >= options_.max_iterations) return Status::max_iterations;
    if (options_.clock != nullptr && now() - start > options_.time_budget) return Status::deadline;
    s = take_step(nlp, x0, tol, penalty, c);
    if (!usable(s)) return s;
    ++stats_.iterations;
  }
}

// The linearisation's one collocation call then starts from settled stages: its defects and
// sensitivities are those of the collocation map the merit evaluates (a failure here leaves a
// cold warm start and the linearisation reports it).
template <OcpModel M>
Status SqpSolver<M>::linearise(Nlp& nlp, Counters& c) noexcept {
  if (settle()) {
    nlp.settle_warm_starts();
    const auto& it = nlp.iterate;
    State x_end;
    for (int k = 0; k < M::N; ++k)
      integrate_settled<M>(nlp.integrator, nlp.warm[k], it.x[k].data(), it.u[k].data(), it.p[k].data(), x_end.data());
  }
  const double start = now();
  const Status s = nlp.linearise(options_.hessian, options_.hessian_regularisation, c);
  stats_.linearisation_time = options_.clock != nullptr ? options_.clock() - start : 0.0;
  return s;
}

// One iteration after the linearisation: the rest of an exact Hessian, the QP, the line search,
// the step. The dual iterate takes the QP's full step whatever alpha.
template <OcpModel M>
Status SqpSolver<M>::take_step(Nlp& nlp, const State& x0, const QpTolerances& tol, Scalar& penalty,
                                Counters& c) noexcept {
  auto& it = nlp.iterate;
  if (exact()) {
    if (nlp::add_model_curvature<M>(nlp.qp, it.multipliers, nlp.integrator, nlp.warm, it.x, it.u, it.p)) {
      if (!nlp.state.curvature_in_qp()) nlp.state.qp = nlp::QpState::curvature;
    } else {
      nlp::use_gauss_newton_hessian(nlp, options_.hessian_regularisation);
      ++c.curvature_fallbacks;
    }
  }
  const Status s = solve_qp(nlp, x0, tol, c);
  if (!usable(s)) return s;
  penalty = std::max(penalty, Scalar(1.1) * sqp::max_multiplier(nlp.qp_solution) + Scalar(1e-8));
  stats_.step_length = line_search(nlp, x0, tol, penalty, c);
  it.x = nlp.workspace.trial.x;
  it.u = nlp.workspace.trial.u;
  it.multipliers = nlp.qp_solution;
  if (nlp.state.curvature_in_qp()) ++stats_.curvature_steps;
  nlp.state.iterate_moved();
  return s;
}

// The step length along the QP's step d (the trial point is left at it). A full step whose
// predicted decrease is below what the Armijo test can resolve (the merit's rounding plus the
// QP's inexactness, |QP objective - m(d)|) cannot be judged by phi: it is taken unless phi rises
// by more than that.
template <OcpModel M>
scalar_t<M> SqpSolver<M>::line_search(Nlp& nlp, const State& x0, const QpTolerances& tol, Scalar penalty,
                                 Counters& c) noexcept {
  const Scalar model = sqp::model_at_step(nlp.qp, nlp.qp_solution);
  const Scalar predicted = model - sqp::soft_penalty_at_linearisation(nlp.qp) -
                           penalty * sqp::infeasibility_at_linearisation(nlp.qp);
  auto& trial = nlp.workspace.trial;
  trial.x = nlp.iterate.x;
  trial.u = nlp.iterate.u;
  bool ok = true;
  const Scalar phi0 = sqp::merit(nlp, trial.x, trial.u, x0, penalty, settle(), ok);
  const Scalar resolution =
      sqp::merit_resolution<Scalar> * std::max(Scalar(1), std::abs(phi0)) + std::abs(nlp.qp_solution.objective - model);
  const Armijo armijo{phi0, predicted, static_cast<Scalar>(options_.armijo)};
  Scalar alpha = 1;
  Scalar phi = merit_along_step(nlp, x0, penalty, Scalar(1), ok);
  bool accepted = ok && (armijo.holds(Scalar(1), phi) || (-predicted <= resolution && phi <= phi0 + resolution));
  if (!accepted && options_.second_order_correction) accepted = corrected_step(nlp, x0, tol, penalty, armijo, c);
  const Scalar min_step = static_cast<Scalar>(options_.min_step);
  while (!accepted && alpha * Scalar(0.5) >= min_step) {
    alpha *= Scalar(0.5);
    phi = merit_along_step(nlp, x0, penalty, alpha, ok);
    accepted = ok && armijo.holds(alpha, phi);
  }
  if (!accepted) nlp.iterate.point_along_step(nlp.qp_solution, alpha, trial.x, trial.u);
  return alpha;
}

// The second-order correction of a rejected full step; true if the corrected step is accepted
// (then qp_solution is it), else d is restored. The dual iterate is moved to d's multipliers
// first (it takes them in any case), which frees qp_solution for the corrected QP.
template <OcpModel M>
bool SqpSolver<M>::corrected_step(Nlp& nlp, const State& x0, const QpTolerances& tol, Scalar penalty,
                                  const Armijo& armijo, Counters& c) noexcept {
  auto& it = nlp.iterate;
  it.multipliers = nlp.qp_solution;
  bool accepted = false;
  auto& trial = nlp.workspace.trial;
  if (sqp::shift_qp_by_second_order_error(nlp, trial.x, trial.u, settle()) && usable(solve_qp(nlp, x0, tol, c))) {
    bool ok = true;
    const Scalar phi = merit_along_step(nlp, x0, penalty, Scalar(1), ok);
    accepted = ok && armijo.holds(Scalar(1), phi);
  }
  if (accepted) {
    ++stats_.second_order_corrections;
  } else {
    nlp.qp_solution = it.multipliers;
  }
  return accepted;
}

// phi at w + alpha d, the trial point moved there.
template <OcpModel M>
scalar_t<M> SqpSolver<M>::merit_along_step(Nlp& nlp, const State& x0, Scalar penalty, Scalar alpha, bool& ok) noexcept {
  auto& trial = nlp.workspace.trial;
  nlp.iterate.point_along_step(nlp.qp_solution, alpha, trial.x, trial.u);
  ok = true;
  return sqp::merit(nlp, trial.x, trial.u, x0, penalty, settle(), ok);
}

// The QP at the tight tolerances, again at the user's if that fails; if both fail with curvature
// in the Hessian, both again with the next safer Hessian (nlp/regularisation.hpp).
template <OcpModel M>
Status SqpSolver<M>::solve_qp(Nlp& nlp, const State& x0, const QpTolerances& tol, Counters& c) noexcept {
  Status s = Status::success;
  do {
    nlp.ipm.options() = tol.tight;
    s = nlp.solve_qp(x0, options_.qp_max_iterations, options_.accept_capped_qp, c);
    if (!usable(s)) {
      nlp.ipm.options() = tol.user;
      s = nlp.solve_qp(x0, options_.qp_max_iterations, options_.accept_capped_qp, c);
    }
  } while (!usable(s) && nlp::weaken_hessian(nlp, options_.hessian_regularisation, c));
  return s;
}

// SqpOptions::qp_tolerance_ratio times the KKT target, or the user's where those are tighter.
template <OcpModel M>
qp::IpmOptions SqpSolver<M>::tightened(const qp::IpmOptions& user) const noexcept {
  const double t = options_.qp_tolerance_ratio * options_.tolerance;
  qp::IpmOptions o = user;
  o.tol_stat = std::min(o.tol_stat, t);
  o.tol_eq = std::min(o.tol_eq, t);
  o.tol_ineq = std::min(o.tol_ineq, t);
  o.tol_comp = std::min(o.tol_comp, t);
  return o;
}

template <OcpModel M>
Status SqpSolver<M>::finish(Nlp& nlp, Status s) noexcept {
  stats_.status = s;
  nlp.state.finished(s);
  return s;
}

}  // namespace ocpgen
