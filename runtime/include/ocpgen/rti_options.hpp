#pragma once
// Options and statistics of ocpgen::RtiSolver.
#include <limits>

#include "ocpgen/status.hpp"

namespace ocpgen {

// A user clock in seconds (any epoch); only differences are used.
using ClockFunction = double (*)() noexcept;

struct RtiOptions {
  int qp_max_iterations = 50;  // the QP iteration cap (bounded-time mode)
  // A QP stopped by its cap with a finite iterate is still used (the status says max_iterations);
  // false treats it as a failure (the safe control is returned and the iterate is kept).
  bool accept_capped_qp = true;
  double hessian_regularisation = 0.0;  // added to diag(Q), diag(R) of the Gauss-Newton Hessian
  // Add the path rows' curvature sum_i (lam_u,i - lam_l,i) d2h_i/dz2, weighted by the last QP's
  // multipliers, to the Gauss-Newton Hessian (rti_curvature.hpp): in preparation() (the RTI) and
  // in sqp(). A QP that fails with it is solved again with its indefinite node blocks projected,
  // then with Gauss-Newton (RtiStats::curvature_projections, curvature_fallbacks).
  // Ignored unless the model has second derivatives (HasSecondDerivatives). Off by default for
  // both. RTI: a failing feedback QP would be solved again. sqp(), measured (docs/reference.md):
  // it takes the aircraft U-turn at 7 s to Ipopt's optimum where Gauss-Newton stalls, but leads
  // the cart-pole obstacle case from the same guess to another local minimum than Ipopt's.
  bool rti_constraint_curvature = false;
  bool sqp_constraint_curvature = false;
  // sqp() with the Lagrangian's Hessian: the path rows' curvature as above plus the residuals'
  // second derivatives and the dynamics' d2(pi' Phi)/dz2 (central differences of the settled
  // integrator's sensitivities: 2 (nx + nu) integrations per interval and iteration;
  // rti_curvature.hpp). A QP that fails with it falls back as above (projected path-row
  // curvature, then Gauss-Newton). Ignored unless the model has second derivatives. Off by
  // default: an aircraft iteration costs ~15x Gauss-Newton's, and the cart-pole obstacle case
  // goes to another local minimum with it; the aircraft obstacle case needs it (Gauss-Newton's
  // iteration expands by 2.1 per step at Ipopt's optimum there; docs/reference.md).
  bool sqp_exact_hessian = false;
  // sqp() on the exact collocation map: every integration of its linearisation, merit and
  // second-order correction repeated until x_next settles (rti_curvature.hpp, integrate_settled),
  // instead of the RTI's one warm-started call. Implied by sqp_exact_hessian (whose differences
  // need it). Off by default: the flight controller's short SQPs (3 iterations at the first step)
  // are tuned on the single call; with settling the flip scenario's envelope check measured 1.038
  // against its limit 1.02 (docs/rti.md, "SQP").
  bool sqp_settle_integration = false;
  // Full SQP (sqp()): stop when the KKT residual is below the tolerance.
  double sqp_tolerance = 1e-8;
  int sqp_max_iterations = 50;
  // sqp() solves its QPs to at most this times sqp_tolerance (every IpmOptions tolerance).
  double sqp_qp_tolerance_ratio = 0.01;
  double armijo = 1e-4;    // sufficient-decrease fraction of the merit line search
  double min_step = 1e-6;  // smallest line-search step; below it the step is taken anyway
  // When the full step fails the Armijo test, try it once with a second-order correction
  // (rti_sqp.hpp; Nocedal & Wright 2006, sec. 15.6) before backtracking.
  bool second_order_correction = true;
  // feedback() calls in a row whose linearisation fails with finite data (numerical_failure)
  // after which the iterate is rebuilt from the measured state: x0 at every node, the plan's
  // controls clipped into their bounds, multipliers zeroed; then prepared again
  // (RtiStats::iterate_resets). A plan that left the model's domain
  // (the prediction from a 300 m/s state, say) otherwise fails every later preparation. The
  // first failure keeps the plan and returns its safe control. 0: never.
  int reseat_after_failures = 2;
  // Optional clock: times every phase, and sqp() stops with Status::deadline once it has run
  // for sqp_time_budget seconds (the best iterate so far is kept).
  ClockFunction clock = nullptr;
  double sqp_time_budget = std::numeric_limits<double>::infinity();
};

struct RtiStats {
  Status status = Status::success;     // of the last preparation/feedback/sqp call
  Status qp_status = Status::success;  // of the last QP
  int qp_iterations = 0;               // of the last QP
  int sqp_iterations = 0;              // of the last sqp() call
  int second_order_corrections = 0;    // accepted corrected steps of the last sqp() call
  int curvature_steps = 0;             // steps of the last sqp() call from a QP with curvature
  double kkt_residual = 0.0;           // last computed by sqp()
  double step_length = 1.0;            // last line-search step of sqp()
  long preparations = 0, feedbacks = 0, shifts = 0, qp_solves = 0, failures = 0;
  long qp_iterations_total = 0;
  // The constraint curvature's safeguard (rti_curvature.hpp), over all calls: QPs that failed
  // with it and were solved again with its indefinite node blocks projected, and QPs solved again
  // with the Gauss-Newton Hessian (after the projected one failed, or none was indefinite).
  long curvature_projections = 0, curvature_fallbacks = 0;
  long iterate_resets = 0;  // RtiOptions::reseat_after_failures
  // seconds of the last call of each phase, when options.clock is set
  double preparation_time = 0.0, feedback_time = 0.0, sqp_time = 0.0;
};

}  // namespace ocpgen
