#pragma once
// The functions the emit tests compile: built identically (same graph, same node ids) by the
// generator executable, which writes them as C++, and by the test, which evaluates them.
#include <vector>

#include "aircraft_ode.hpp"
#include "emit/cpp_function.hpp"
#include "ocp/problem.hpp"

namespace ocpgen::test {

struct TestFunctions {
  std::vector<emit::CppFunction> functions;
  ad::Sparsity aircraft_jacobian_pattern;  // d f / d [x u], 22 x 26
};

// aircraft_f, aircraft_jacobian_dense, aircraft_jacobian_nonzeros, aircraft_forward (f and the
// variational product [fx Sx, fx Su + fu]), every_op (each operation of the op table and its
// gradient), into `graph`.
TestFunctions build_test_functions(expr::Graph& graph);

// A small but complete problem on the aircraft ODE (parameters wind(3) and v_max; residuals x, u;
// one soft airspeed row; bounds on the surfaces, their rates and the thrust setpoint).
ocp::Problem aircraft_problem();

// The variational right-hand side [fx Sx, fx Su + fu] with S as variables "S[i,j]".
expr::Matrix variational_rhs(const AircraftOde& ode, const expr::Matrix& S, const ad::SparseMatrix& J);

}  // namespace ocpgen::test
