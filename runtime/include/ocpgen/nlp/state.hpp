#pragma once
// The NLP layer's state, in one place: what the QP holds relative to the iterate, and whether the
// integrators' warm starts may be used. Solvers change it only through these transitions.
#include <cstdint>

#include "ocpgen/status.hpp"

namespace ocpgen::nlp {

// stale: the iterate moved (or a linearisation failed) since the QP was built. Otherwise the QP is
// the linearisation at the iterate, with the Hessian named (regularisation.hpp is the ladder).
enum class QpState : std::uint8_t { stale, gauss_newton, curvature, curvature_projected };

// discard: a failure may have left finite garbage in the collocation warm starts (the solution of
// a bad parameter set), so the next linearisation starts every integrator cold.
enum class WarmStarts : std::uint8_t { usable, discard };

struct NlpState {
  QpState qp = QpState::stale;
  WarmStarts warm = WarmStarts::usable;
  // Linearisations in a row that failed at finite data, counted by the RTI's feedback (its
  // reseat rule, rti_options.hpp) and cleared by any successful linearisation.
  int failed_linearisations = 0;
  // Bumped by every linearisation and every QP solve: a solver that stored it after its QP
  // knows whether the QP, its solution and the QP solver's factorisation are still its own.
  std::uint32_t revision = 0;

  bool prepared() const noexcept { return qp != QpState::stale; }
  bool curvature_in_qp() const noexcept { return qp == QpState::curvature || qp == QpState::curvature_projected; }
  void iterate_moved() noexcept { qp = QpState::stale; }
  // A call ended with s: any failure but a capped iteration discards the warm starts.
  void finished(Status s) noexcept {
    if (s != Status::success && s != Status::max_iterations) warm = WarmStarts::discard;
  }
};

// Counters of the QPs a solver solved through the NLP layer, and of the Hessian ladder's steps
// (regularisation.hpp): QPs solved again with their indefinite node blocks projected, and QPs
// solved again with the Gauss-Newton Hessian.
struct QpCounters {
  Status qp_status = Status::success;  // of the last QP
  int qp_iterations = 0;               // of the last QP
  long qp_solves = 0, qp_iterations_total = 0;
  long curvature_projections = 0, curvature_fallbacks = 0;
};

}  // namespace ocpgen::nlp
