#pragma once
// ocpgen::RtiWithSqp<M>: an RtiSolver with an SqpSolver on its iterate, the pair a generated
// solver is (the RTI at every step, the full SQP at events, one NLP layer between them, so the
// big objects are held once).
#include "ocpgen/rti/rti_solver.hpp"
#include "ocpgen/sqp/sqp_options.hpp"
#include "ocpgen/sqp/sqp_solver.hpp"

namespace ocpgen {

template <OcpModel M>
class RtiWithSqp : public RtiSolver<M> {
 public:
  using State = typename RtiSolver<M>::State;

  // Full SQP from the current iterate, with its own options and statistics.
  Status sqp(const State& x0) noexcept { return sqp_.solve(this->nlp(), x0); }
  SqpOptions& sqp_options() noexcept { return sqp_.options(); }
  const SqpStats& sqp_stats() const noexcept { return sqp_.stats(); }

 private:
  SqpSolver<M> sqp_;
};

}  // namespace ocpgen
