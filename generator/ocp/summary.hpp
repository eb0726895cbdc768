#pragma once
// The report of `ocpgen check`: sizes, constraints by kind, discretization, the structural sparsity
// of every Jacobian the generated code evaluates, and operation counts of those functions.
#include <string>

#include "ocp/problem.hpp"

namespace ocpgen::ocp {

struct ConstraintCounts {
  int linear_hard = 0, nonlinear_hard = 0, soft = 0;
  int total() const { return linear_hard + nonlinear_hard + soft; }
};
ConstraintCounts count_constraints(const Problem& problem, const ConstraintRows& rows);

// Plain text, one fact per line; deterministic (same problem, same bytes).
std::string summarize(const Problem& problem);

const char* integrator_name(Integrator integrator);

}  // namespace ocpgen::ocp
