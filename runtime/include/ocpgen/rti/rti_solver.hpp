#pragma once
// ocpgen::RtiSolver<M>: the real-time iteration on the NLP layer (nlp/ocp_nlp.hpp). Diehl, Bock,
// Schloeder, SIAM J. Control Optim. 43(5), 2005, as used by Gros, Quirynen, Diehl, CDC 2012:
// preparation() linearises at the current iterate (integration with sensitivities, residuals,
// constraints: everything that does not need the new state), feedback(x0) embeds the measured
// state as the QP's fixed x_0, solves the QP, takes the full step and returns u0; shift() moves
// the iterate one interval forward. On any failure the iterate is kept and the returned control
// is its first one (after shift(): the previous plan's next control). The full SQP on the same
// iterate is sqp/sqp_solver.hpp (SqpSolver::solve(rti.nlp(), x0)). RtiScheme::advanced_step moves
// the QP into preparation(), solved at the state shift() predicted, and makes feedback(x0) its
// tangential predictor (rti/advanced_step.hpp), with the standard feedback as its safeguard.
#include <array>

#include "ocpgen/linalg/all_finite.hpp"
#include "ocpgen/model.hpp"
#include "ocpgen/nlp/ocp_nlp.hpp"
#include "ocpgen/nlp/regularisation.hpp"
#include "ocpgen/rti/advanced_step.hpp"
#include "ocpgen/rti/qp_warm_start.hpp"
#include "ocpgen/rti/rti_options.hpp"
#include "ocpgen/status.hpp"

namespace ocpgen {

template <OcpModel M>
class RtiSolver {
 public:
  using Model = M;
  using Nlp = nlp::OcpNlp<M>;
  using Scalar = scalar_t<M>;
  static constexpr int N = M::N, nx = M::nx, nu = M::nu, np = M::np;
  static constexpr int nh = M::nh, nhN = M::nhN;
  static constexpr qp::Dims dims = Nlp::dims;
  using State = std::array<Scalar, nx>;
  using Control = std::array<Scalar, nu>;
  using Parameters = std::array<Scalar, np>;
  using Qp = typename Nlp::Qp;
  using QpSolution = typename Nlp::QpSolution;

  // Per-node data, k = 0..N, initialised from M::default_parameters.
  Parameters& parameters(int k) noexcept { return nlp_.iterate.p[k]; }
  const Parameters& parameters(int k) const noexcept { return nlp_.iterate.p[k]; }

  // The iterate: states k = 0..N, controls k = 0..N-1.
  void set_state_guess(int k, const State& x) noexcept;
  void set_control_guess(int k, const Control& u) noexcept;
  const State& state(int k) const noexcept { return nlp_.iterate.x[k]; }
  const Control& control(int k) const noexcept { return nlp_.iterate.u[k]; }

  // Multipliers and slacks of the iterate (the last accepted QP solution, QP sign conventions:
  // see qp/ocp_qp.hpp); x and u in it are the last step. Writable so a user can restore them.
  QpSolution& multipliers() noexcept { return nlp_.iterate.multipliers; }
  const QpSolution& multipliers() const noexcept { return nlp_.iterate.multipliers; }
  // Path-constraint values h at the point of the last linearisation: k = 0..N-1, and at N.
  const std::array<Scalar, nh>& constraint_values(int k) const noexcept { return nlp_.h[k]; }
  const std::array<Scalar, nhN>& terminal_constraint_values() const noexcept { return nlp_.hN; }
  // The QP of the last linearisation (x0 as of the last feedback or kkt_residual), for inspection.
  const Qp& qp() const noexcept { return nlp_.qp; }

  RtiOptions& options() noexcept { return options_; }
  const RtiOptions& options() const noexcept { return options_; }
  qp::IpmOptions& qp_options() noexcept { return nlp_.ipm.options(); }
  const RtiStats& stats() const noexcept { return stats_; }
  // The NLP layer this solver iterates on, for a second solver on the same iterate.
  Nlp& nlp() noexcept { return nlp_; }
  const Nlp& nlp() const noexcept { return nlp_; }

  // advanced_step: the QP too, with x_0 = state(0) (the prediction after shift()).
  Status preparation() noexcept;
  Status feedback(const State& x0, Control& u0) noexcept;
  // advanced_step: state(0) becomes the prediction from the last feedback's x0 and u0.
  void shift() noexcept;

  // Max-norm KKT residual of the multiple-shooting NLP at the last linearisation's point with
  // the stored multipliers and slacks (stationarity, dynamics and x0 = x_0, inequalities,
  // complementarity), or infinity if that linearisation failed or the iterate moved since.
  Scalar kkt_residual(const State& x0) noexcept { return nlp_.kkt_residual(x0); }

 private:
  Status prepare_for_feedback(const State& x0) noexcept;
  Status solve_feedback_qp(const State& x0) noexcept;
  double now() const noexcept { return options_.clock != nullptr ? options_.clock() : 0.0; }
  double elapsed_since(double start) const noexcept { return options_.clock != nullptr ? options_.clock() - start : 0.0; }
  Status finish(Status s) noexcept;

  Nlp nlp_;
  RtiOptions options_;
  RtiStats stats_;
  AdvancedStep<M> advanced_;
  // The iterate's multipliers are the last accepted QP solution's, shifted with it: a warm start
  // for the next QP (RtiOptions::qp_warm_start). False after a guess was set, a failed feedback
  // and a reseat, whose multipliers belong to no QP of this iterate.
  bool warm_multipliers_ = false;
};

template <OcpModel M>
void RtiSolver<M>::set_state_guess(int k, const State& x) noexcept {
  nlp_.iterate.x[k] = x;
  nlp_.state.iterate_moved();
  warm_multipliers_ = false;
}

template <OcpModel M>
void RtiSolver<M>::set_control_guess(int k, const Control& u) noexcept {
  nlp_.iterate.u[k] = u;
  nlp_.state.iterate_moved();
  warm_multipliers_ = false;
}

template <OcpModel M>
Status RtiSolver<M>::preparation() noexcept {
  const double start = now();
  ++stats_.preparations;
  const Status s = nlp_.linearise(options_.hessian, options_.hessian_regularisation, stats_);
  if (s == Status::success && options_.scheme == RtiScheme::advanced_step) {
    const State x_pred = nlp_.iterate.x[0];
    const Status qp = solve_feedback_qp(x_pred);
    advanced_.solved_at_prediction(nlp_, qp, Nlp::usable(qp, options_.accept_capped_qp));
  }
  stats_.preparation_time = elapsed_since(start);
  return finish(s);
}

template <OcpModel M>
Status RtiSolver<M>::feedback(const State& x0, Control& u0) noexcept {
  const double start = now();
  ++stats_.feedbacks;
  auto& it = nlp_.iterate;
  u0 = it.u[0];  // the safe control, unless a usable QP step arrives
  const bool finite = all_finite(x0.data(), nx);
  const bool advanced = finite && options_.scheme == RtiScheme::advanced_step;
  Status s = finite ? Status::success : Status::nonfinite_input;
  const bool predicted = advanced && advanced_.answers(nlp_, x0, options_.max_prediction_deviation, stats_);
  if (predicted) {
    s = nlp_.model_defined_at(x0) ? advanced_.qp_status() : Status::numerical_failure;
  } else if (s == Status::success) {
    // Otherwise the standard feedback, whose own preparation (if one is due) solves no QP at the
    // plan's x_0: the QP at x0 follows.
    if (!nlp_.state.prepared()) {
      options_.scheme = RtiScheme::standard;
      s = prepare_for_feedback(x0);
      options_.scheme = advanced ? RtiScheme::advanced_step : options_.scheme;
    }
    if (s == Status::success && !nlp_.model_defined_at(x0)) s = Status::numerical_failure;
    if (s == Status::success) s = solve_feedback_qp(x0);
  }
  if (Nlp::usable(s, options_.accept_capped_qp)) {
    it.point_along_step(nlp_.qp_solution, Scalar(1), it.x, it.u);
    if (s != Status::success) it.clamp_controls_to_bounds();
    if (predicted) advanced_.correct_first_control(it, x0);
    it.x[0] = x0;
    it.multipliers = nlp_.qp_solution;
    nlp_.state.iterate_moved();  // the QP belongs to the previous iterate now
    u0 = it.u[0];
  }
  warm_multipliers_ = Nlp::usable(s, options_.accept_capped_qp);
  if (advanced) advanced_.applied(x0, u0);
  stats_.feedback_time = elapsed_since(start);
  return finish(s);
}

// The QP, warm-started if RtiOptions::qp_warm_start says so and the iterate holds a solution,
// then cold with the next safer Hessian while it fails (nlp/regularisation.hpp): no second solve
// with the same Hessian, whose time a bounded-time caller (qp_max_iterations) has not budgeted.
// A warm solve starts from the iterate's multipliers and slacks and a
// zero step; the IPM's warm-start options are restored after each solve, since the SQP solves its
// QPs with the same solver.
template <OcpModel M>
Status RtiSolver<M>::solve_feedback_qp(const State& x0) noexcept {
  qp::IpmOptions& o = nlp_.ipm.options();
  const auto solve = [&](bool warm) {
    const qp::IpmOptions saved = o;
    if (warm) detail::seed_shifted_solution(nlp_.iterate, nlp_.qp_solution);
    o.warm_start = warm;
    if (warm) o.warm_start_floor = options_.qp_warm_start_floor;
    const Status s = nlp_.solve_qp(x0, options_.qp_max_iterations, options_.accept_capped_qp, stats_);
    o.warm_start = saved.warm_start;
    o.warm_start_floor = saved.warm_start_floor;
    return s;
  };
  const bool warm = options_.qp_warm_start && warm_multipliers_;
  Status s = solve(warm);
  while (!Nlp::usable(s, options_.accept_capped_qp) &&
         nlp::weaken_hessian(nlp_, options_.hessian_regularisation, stats_))
    s = solve(false);
  return s;
}

template <OcpModel M>
void RtiSolver<M>::shift() noexcept {
  ++stats_.shifts;
  const bool predicted = options_.scheme == RtiScheme::advanced_step && advanced_.predict(nlp_);
  nlp_.shift();
  if (predicted) nlp_.iterate.x[0] = advanced_.prediction();
}

// feedback()'s preparation, with the iterate rebuilt after RtiOptions::reseat_after_failures
// linearisations in a row failed at finite data.
template <OcpModel M>
Status RtiSolver<M>::prepare_for_feedback(const State& x0) noexcept {
  const Status s = preparation();
  if (s != Status::numerical_failure) return s;
  const int failed = ++nlp_.state.failed_linearisations;
  const int limit = options_.reseat_after_failures;
  if (limit <= 0 || failed < limit || !nlp_.model_defined_at(x0)) return s;
  // x0 at every node: each interval then starts where the model is defined (integrating the old
  // plan's controls from x0 instead can leave the domain again, measured on the aircraft flying
  // backwards).
  ++stats_.iterate_resets;
  nlp_.reseat(x0);
  warm_multipliers_ = false;
  return preparation();
}

template <OcpModel M>
Status RtiSolver<M>::finish(Status s) noexcept {
  stats_.status = s;
  if (s != Status::success) ++stats_.failures;
  nlp_.state.finished(s);
  return s;
}

}  // namespace ocpgen
