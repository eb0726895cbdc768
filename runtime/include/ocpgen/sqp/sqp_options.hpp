#pragma once
// Options and statistics of ocpgen::SqpSolver.
#include <limits>
#include <type_traits>

#include "ocpgen/nlp/clock.hpp"
#include "ocpgen/nlp/hessian.hpp"
#include "ocpgen/nlp/state.hpp"
#include "ocpgen/status.hpp"

namespace ocpgen {

// Fields ordered by size (the solver is held in one object whose size is watched).
struct SqpOptions {
  // Stop when the NLP's KKT residual (nlp/kkt_residual.hpp) is below the tolerance.
  double tolerance = 1e-8;
  // The QP of every iteration is solved to at most this times the tolerance (every IpmOptions
  // tolerance): its residuals are the step's error, and the KKT residual is measured with its
  // multipliers, so a QP stopped at the target leaves the SQP there (measured: pendulum fixed
  // point moved by 8e-8, KKT stalling at 2.6e-8 with 1e-8 QPs).
  double qp_tolerance_ratio = 0.01;
  double hessian_regularisation = 0.0;  // added to diag(Q), diag(R) of the Gauss-Newton Hessian
  double armijo = 1e-4;                 // sufficient-decrease fraction of the merit line search
  double min_step = 1e-6;  // smallest line-search step; below it the step is taken anyway
  // Optional clock: times the call, which stops with Status::deadline once it has run for
  // time_budget seconds (the best iterate so far is kept).
  ClockFunction clock = nullptr;
  double time_budget = std::numeric_limits<double>::infinity();
  int max_iterations = 50;
  int qp_max_iterations = 50;
  bool accept_capped_qp = true;  // a capped QP's finite step is still taken
  // The QP's Hessian (nlp/hessian.hpp); ignored unless the model has second derivatives. A QP
  // that fails with curvature falls back along nlp/regularisation.hpp's ladder. Gauss-Newton by
  // default. Measured (docs/reference.md): constraint_curvature takes the aircraft U-turn at 7 s
  // to Ipopt's optimum where Gauss-Newton stalls, but leads the cart-pole obstacle case from the
  // same guess to another local minimum than Ipopt's; exact (an aircraft iteration ~15x
  // Gauss-Newton's) is what the aircraft obstacle case needs (Gauss-Newton's iteration expands by
  // 2.1 per step at Ipopt's optimum there).
  nlp::HessianMode hessian = nlp::HessianMode::gauss_newton;
  // The NLP with the exact collocation map: every integration of the linearisation, the merit
  // and the second-order correction repeated until x_next settles (integrators/settled.hpp)
  // instead of the RTI's one warm-started call. Implied by the exact Hessian. Off by default: the
  // flight controller's short SQPs (3 iterations at the first step) are tuned on the single call
  // (docs/rti.md, "SQP").
  bool settle_integration = false;
  // When the full step fails the Armijo test, try it once with a second-order correction
  // (Nocedal & Wright 2006, sec. 15.6) before backtracking.
  bool second_order_correction = true;

  // The defaults of a solver in Scalar: in float the KKT tolerance is the float QP's stationarity
  // tolerance, 1e-2, and the QPs are solved to their own defaults (ratio 1: a tighter QP than
  // qp::IpmOptions::defaults<float> is beyond what float resolves; docs/precision.md).
  template <class Scalar>
  static constexpr SqpOptions defaults() noexcept {
    SqpOptions o;
    if constexpr (std::is_same_v<Scalar, float>) {
      o.tolerance = 1e-2;
      o.qp_tolerance_ratio = 1.0;
    }
    return o;
  }
};

// Of the last call.
struct SqpStats {
  Status status = Status::success;
  int iterations = 0;
  int second_order_corrections = 0;  // accepted corrected steps
  int curvature_steps = 0;           // steps from a QP with curvature
  // The Hessian ladder's steps (nlp/regularisation.hpp): QPs solved again with their indefinite
  // node blocks projected, and with the Gauss-Newton Hessian.
  int curvature_projections = 0, curvature_fallbacks = 0;
  double kkt_residual = 0.0;  // at the last linearisation
  double step_length = 1.0;   // the last line-search step
  // seconds of the call and of its last linearisation, when options.clock is set
  double time = 0.0, linearisation_time = 0.0;
};

}  // namespace ocpgen
