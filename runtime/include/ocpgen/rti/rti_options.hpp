#pragma once
// Options and statistics of ocpgen::RtiSolver.
#include "ocpgen/nlp/clock.hpp"
#include "ocpgen/nlp/hessian.hpp"
#include "ocpgen/nlp/state.hpp"
#include "ocpgen/status.hpp"

namespace ocpgen {

// standard: feedback(x0) solves the QP with the measured x0 (Diehl, Bock, Schloeder 2005).
// advanced_step: the QP moves into preparation(), solved at the state shift() predicted, and
// feedback(x0) is its tangential predictor (rti/advanced_step.hpp; docs/rti.md).
enum class RtiScheme { standard, advanced_step };

struct RtiOptions {
  RtiScheme scheme = RtiScheme::advanced_step;
  // advanced_step: feedback(x0) solves the QP at x0 as the standard scheme does when
  // max_i |x0_i - x_pred_i| / s_i exceeds this (the linear prediction's range), s_i the width of
  // the state's bounds if it has finite ones, else max(1, |x_pred_i|) (rti/advanced_step.hpp).
  double max_prediction_deviation = 0.1;
  int qp_max_iterations = 50;  // the QP iteration cap (bounded-time mode)
  // A QP stopped by its cap with a finite iterate is still used (the status says max_iterations);
  // false treats it as a failure (the safe control is returned and the iterate is kept).
  bool accept_capped_qp = true;
  // The RTI's QP starts from the last accepted QP solution's multipliers and slacks, shifted one
  // stage with the iterate (nlp/iterate.hpp), and a zero step, instead of the IPM's cold start;
  // multipliers and slacks raised to at least qp_warm_start_floor (IpmOptions::warm_start_floor:
  // a floor of 1e-1 keeps the worst QP near the cold start's iterations where a change of the
  // active set makes the shifted multipliers a poor start; docs/rti.md).
  // Cold whenever the iterate holds no such solution (the first step, a guess set, a failed
  // feedback, a reseat); the Hessian ladder's QPs after a failed one start cold (docs/rti.md,
  // "Warm-started QP").
  bool qp_warm_start = true;
  double qp_warm_start_floor = 1e-1;
  double hessian_regularisation = 0.0;  // added to diag(Q), diag(R) of the Gauss-Newton Hessian
  // constraint_curvature adds the path rows' curvature, weighted by the last QP's multipliers, to
  // the Gauss-Newton Hessian in preparation() (nlp/hessian.hpp; exact acts as it here: the RTI
  // has no second derivatives of the dynamics). A feedback QP that fails with it is solved again
  // with its indefinite node blocks projected, then with Gauss-Newton (nlp/regularisation.hpp).
  // Ignored unless the model has second derivatives.
  nlp::HessianMode hessian = nlp::HessianMode::gauss_newton;
  // feedback() calls in a row whose linearisation fails with finite data (numerical_failure)
  // after which the iterate is rebuilt from the measured state: x0 at every node, the plan's
  // controls clipped into their bounds, multipliers zeroed; then prepared again
  // (RtiStats::iterate_resets). A plan that left the model's domain (the prediction from a
  // 300 m/s state, say) otherwise fails every later preparation. The first failure keeps the
  // plan and returns its safe control. 0: never.
  int reseat_after_failures = 2;
  ClockFunction clock = nullptr;  // optional: times every phase
};

// The QP counters (nlp/state.hpp) count the QPs of these calls.
struct RtiStats : nlp::QpCounters {
  Status status = Status::success;  // of the last preparation/feedback call
  long preparations = 0, feedbacks = 0, shifts = 0, failures = 0;
  long iterate_resets = 0;  // RtiOptions::reseat_after_failures
  // advanced_step: feedbacks answered by the tangential predictor, and feedbacks that solved the
  // QP at the measured state instead (no usable QP at the prediction, or x0 too far from it);
  // the last feedback's deviation, in the measure of RtiOptions::max_prediction_deviation
  // (infinity when there was no QP at a prediction).
  long predictor_feedbacks = 0, predictor_fallbacks = 0;
  double prediction_deviation = 0.0;
  // seconds of the last call of each phase, when options.clock is set
  double preparation_time = 0.0, feedback_time = 0.0;
};

}  // namespace ocpgen
