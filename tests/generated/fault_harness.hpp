#pragma once
// The run-time fault matrix's common parts: one fault (how it is injected, the status it must
// give, what recovery means), the solver in straight flight at trim, and the checks every case
// makes (the applied control is finite and within the actuator bounds).
#include <gtest/gtest.h>

#include <aircraft_solver.hpp>
#include <array>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "trim.hpp"

namespace fault_matrix {

using Solver = ::aircraft::Solver;
using State = Solver::State;
using Control = Solver::Control;
using ocpgen::Status;

// What the next good call after the fault must give.
enum class Recovery {
  equal_to_fresh,  // the fault left no trace: bit for bit a fresh solver's control
  close_to_fresh,  // the fault kept the integrators' warm starts (a refused capped QP): within tolerance
  succeeds,        // the fault moved the iterate: the next call succeeds, nothing more is promised
};

struct FaultCase {
  std::string name;  // the test's name: letters, digits and underscores
  // Injects the fault into the solver (parameters, options, the iterate) and/or into x0, the
  // state the faulty calls measure. The harness restores parameters and options afterwards.
  std::function<void(Solver&, State& x0)> inject;
  Status expected;    // the status of the last faulty feedback()
  Recovery recovery;  // measured from a cold start
  int steps = 1;      // closed-loop steps (preparation, feedback, shift) with the fault held
};

inline void PrintTo(const FaultCase& c, std::ostream* os) { *os << c.name; }
inline std::string case_name(const ::testing::TestParamInfo<FaultCase>& info) { return info.param.name; }

// The trim at 50 m/s: reference and guess at every node, moving along +x.
const flight::Trim& trim();
std::unique_ptr<Solver> trimmed_solver();
// The measured state of the good calls: the trim rolled by 10 degrees, 2 m/s faster, pitching.
State perturbed_trim();
// One closed-loop step against the simulator's plant from x (preparation, feedback, plant, shift,
// reference advanced): x becomes the next measured state.
void closed_loop_step(Solver& solver, State& x, double& t);

// The control is finite and within the actuator bounds (rates within du_max, thrust in [0, 1]).
void expect_applicable(const Control& u, const std::array<double, 3>& du_max, const std::string& where);

// Every case of the matrix, by family (fault_cases.cpp).
std::vector<FaultCase> state_cases();
std::vector<FaultCase> parameter_cases();
std::vector<FaultCase> bound_cases();
std::vector<FaultCase> impossible_state_cases();
std::vector<FaultCase> qp_cap_cases();
std::vector<FaultCase> integration_cases();

}  // namespace fault_matrix
