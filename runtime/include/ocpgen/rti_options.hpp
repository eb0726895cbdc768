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
  double kkt_residual = 0.0;           // last computed by sqp()
  double step_length = 1.0;            // last line-search step of sqp()
  long preparations = 0, feedbacks = 0, shifts = 0, qp_solves = 0, failures = 0;
  long qp_iterations_total = 0;
  // seconds of the last call of each phase, when options.clock is set
  double preparation_time = 0.0, feedback_time = 0.0, sqp_time = 0.0;
};

}  // namespace ocpgen
