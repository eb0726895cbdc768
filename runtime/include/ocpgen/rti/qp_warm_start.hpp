#pragma once
// The RTI's QP warm start (RtiOptions::qp_warm_start): the iterate's multipliers and slacks, which
// shift() moved one stage forward with the states and controls (nlp/iterate.hpp; Diehl, Bock,
// Schloeder 2005, sec. 4.2), with a zero step. The step is zero, not the last one shifted: the last
// step is in the iterate already, and an RTI iterate near convergence asks for a small one.
#include "ocpgen/model.hpp"
#include "ocpgen/nlp/iterate.hpp"

namespace ocpgen::detail {

template <OcpModel M>
void seed_shifted_solution(const nlp::Iterate<M>& it, typename nlp::Iterate<M>::Multipliers& sol) noexcept {
  sol = it.multipliers;
  for (auto& x : sol.x) x.setZero();
  for (auto& u : sol.u) u.setZero();
}

}  // namespace ocpgen::detail
