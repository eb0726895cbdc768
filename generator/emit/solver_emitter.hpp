#pragma once
// The generated solver `<name>_solver.hpp`: `<name>::Solver`, ocpgen::RtiSolver over the
// generated Model with typed, named access to parameters, states and controls
// (templates/solver.hpp.mustache), and `<name>_solver.cpp`, the one file that instantiates it
// (templates/solver.cpp.mustache).
#include <vector>

#include "emit/generated_file.hpp"
#include "ocp/problem.hpp"

namespace ocpgen::emit {

std::vector<GeneratedFile> emit_solver(const ocp::Problem& problem);

}  // namespace ocpgen::emit
