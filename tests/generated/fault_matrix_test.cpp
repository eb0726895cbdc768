// The run-time fault matrix of the generated aircraft solver: every case (fault_cases.cpp) gives
// its status, an applied control that is finite and within the actuator bounds at every faulty
// step, and a next good call that succeeds (the same control as a fresh solver's, bit for bit,
// where the fault leaves no trace). Each case runs from a cold start and after three steps of
// closed-loop flight against the simulator's plant (there compared with a twin that flew the same
// steps without the fault).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "aircraft_plant.hpp"
#include "fault_harness.hpp"

namespace fault_matrix {

namespace {

constexpr int N = Solver::N;
// A recovery after the fault dropped the integrators' warm starts differs from an undisturbed
// twin's by the collocation's stopping tolerance (1e-10) carried through the QP.
constexpr double twin_tolerance = 1e-6;

using Saved = std::array<Solver::Parameters, N + 1>;

// Runs the fault's closed-loop steps with x0 = the fault's version of x_good; restores the
// parameters and options afterwards. Returns the status of the last feedback().
Status run_fault(Solver& s, const FaultCase& c, const State& x_good) {
  const auto du_max = s.du_max(0);
  Saved saved;
  for (int k = 0; k <= N; ++k) saved[k] = s.parameters(k);
  const ocpgen::RtiOptions options = s.options();
  const ocpgen::qp::IpmOptions qp_options = s.qp_options();
  State x = x_good;
  c.inject(s, x);
  Status status = Status::success;
  for (int step = 0; step < c.steps; ++step) {
    if (step > 0) s.shift();
    s.preparation();  // a failure here is retried by feedback(), which reports the step's status
    Control u{};
    status = s.feedback(x, u);
    EXPECT_EQ(s.stats().status, status);
    expect_applicable(u, du_max, "faulty step " + std::to_string(step));
  }
  for (int k = 0; k <= N; ++k) s.parameters(k) = saved[k];
  s.options() = options;
  s.qp_options() = qp_options;
  return status;
}

// The next good call: preparation() and feedback(x), which must succeed. After a fault that
// moved the plan off the model's domain (Recovery::succeeds) the plan may keep failing until
// feedback() rebuilds it from x (RtiOptions::reseat_after_failures failing calls in a row): the
// solver must be back to full success within that many good cycles plus one.
Control recover(Solver& s, const State& x, Recovery recovery = Recovery::equal_to_fresh) {
  const int cycles = recovery == Recovery::succeeds ? s.options().reseat_after_failures + 1 : 1;
  Control u{};
  for (int cycle = 0; cycle < cycles; ++cycle) {
    if (cycle > 0) s.shift();
    const Status prepared = s.preparation();
    const Status fed = s.feedback(x, u);
    expect_applicable(u, s.du_max(0), "recovery cycle " + std::to_string(cycle));
    if (prepared == Status::success && fed == Status::success) return u;
  }
  ADD_FAILURE() << "no full recovery in " << cycles << " good cycles";
  return u;
}

void expect_close(const Control& u, const Control& expected, double tolerance) {
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(u[i], expected[i], tolerance) << "control " << i;
}

class FaultAtColdStart : public ::testing::TestWithParam<FaultCase> {};
class FaultWhileFlying : public ::testing::TestWithParam<FaultCase> {};

TEST_P(FaultAtColdStart, GivesItsStatusAnApplicableControlAndRecovers) {
  const FaultCase& c = GetParam();
  const State x = perturbed_trim();
  auto solver = trimmed_solver();
  const Status s = run_fault(*solver, c, x);
  EXPECT_EQ(s, c.expected) << ocpgen::to_string(s);
  const Control after = recover(*solver, x, c.recovery);
  auto fresh = trimmed_solver();
  const Control expected = recover(*fresh, x);
  if (c.recovery == Recovery::equal_to_fresh) {
    EXPECT_EQ(after, expected) << "the fault left a trace";
  } else if (c.recovery == Recovery::close_to_fresh) {
    expect_close(after, expected, twin_tolerance);
  }
}

TEST_P(FaultWhileFlying, GivesItsStatusAnApplicableControlAndRecovers) {
  const FaultCase& c = GetParam();
  auto solver = trimmed_solver(), twin = trimmed_solver();
  State x = perturbed_trim(), x_twin = x;
  double t = 0.0, t_twin = 0.0;
  for (int step = 0; step < 3; ++step) {
    closed_loop_step(*solver, x, t);
    closed_loop_step(*twin, x_twin, t_twin);
  }
  const Status s = run_fault(*solver, c, x);
  EXPECT_EQ(s, c.expected) << ocpgen::to_string(s);
  const Control after = recover(*solver, x, c.recovery);
  const Control expected = recover(*twin, x);
  if (c.recovery != Recovery::succeeds) expect_close(after, expected, twin_tolerance);
}

#define FAULT_FAMILY(family, cases)                                                              \
  INSTANTIATE_TEST_SUITE_P(family, FaultAtColdStart, ::testing::ValuesIn(cases()), case_name); \
  INSTANTIATE_TEST_SUITE_P(family, FaultWhileFlying, ::testing::ValuesIn(cases()), case_name)

FAULT_FAMILY(State, state_cases);
FAULT_FAMILY(Parameters, parameter_cases);
FAULT_FAMILY(ContradictoryBounds, bound_cases);
FAULT_FAMILY(ImpossibleStates, impossible_state_cases);
FAULT_FAMILY(QpCap, qp_cap_cases);
FAULT_FAMILY(Integrations, integration_cases);

// sqp() with a budget: a fake clock that advances by `tick` seconds per reading, so the
// deadline falls at a reproducible point, or an iteration cap.
struct SqpBudget {
  std::string name;
  double tick;    // seconds per clock reading; 0: no clock
  double budget;  // SqpOptions::time_budget
  int max_iterations;
  Status expected;
  int min_iterations, max_iterations_taken;  // the iterations it may take before it stops
};

double fake_time = 0.0, fake_tick = 0.0;
double fake_clock() noexcept { return fake_time += fake_tick; }

class SqpPastItsBudget : public ::testing::TestWithParam<SqpBudget> {};

TEST_P(SqpPastItsBudget, StopsWithItsStatusAndAFiniteIterateAndTheNextRtiStepRecovers) {
  const SqpBudget& b = GetParam();
  const State x = perturbed_trim();
  auto solver = trimmed_solver();
  const auto du_max = solver->du_max(0);
  fake_time = 0.0;
  fake_tick = b.tick;
  solver->sqp_options().clock = b.tick > 0.0 ? fake_clock : nullptr;
  solver->sqp_options().time_budget = b.budget;
  solver->sqp_options().max_iterations = b.max_iterations;
  const Status s = solver->sqp(x);
  EXPECT_EQ(s, b.expected) << ocpgen::to_string(s);
  EXPECT_EQ(solver->sqp_stats().status, b.expected);
  EXPECT_GE(solver->sqp_stats().iterations, b.min_iterations);
  EXPECT_LE(solver->sqp_stats().iterations, b.max_iterations_taken);
  EXPECT_TRUE(std::isfinite(solver->sqp_stats().kkt_residual));
  for (int k = 0; k <= N; ++k) {
    for (const double v : solver->state(k)) ASSERT_TRUE(std::isfinite(v)) << "node " << k;
  }
  expect_applicable(solver->control(0), du_max, "the SQP's first control");
  solver->sqp_options() = ocpgen::SqpOptions{};
  const Control after = recover(*solver, x);
  if (solver->sqp_stats().iterations == 0) {
    // A deadline is a failure: the integrators start cold, as a fresh solver's do. A capped SQP
    // keeps their warm starts, which moves the next linearisation by the collocation tolerance.
    auto fresh = trimmed_solver();
    const Control expected = recover(*fresh, x);
    if (b.expected == Status::deadline) {
      EXPECT_EQ(after, expected) << "an SQP stopped before its first step left a trace";
    } else {
      expect_close(after, expected, twin_tolerance);
    }
  }
}

// Readings per iteration: two in preparation(), one at the deadline test; one at the start.
INSTANTIATE_TEST_SUITE_P(
    Sqp, SqpPastItsBudget,
    ::testing::Values(SqpBudget{"deadline_before_the_first_step", 1.0, 0.5, 50, Status::deadline, 0, 0},
                      SqpBudget{"deadline_after_two_steps", 1.0, 6.5, 50, Status::deadline, 2, 2},
                      SqpBudget{"zero_budget", 1e-9, 0.0, 50, Status::deadline, 0, 0},
                      SqpBudget{"iteration_cap_of_one", 0.0, 0.0, 1, Status::max_iterations, 1, 1},
                      SqpBudget{"iteration_cap_of_zero", 0.0, 0.0, 0, Status::max_iterations, 0, 0}),
    [](const ::testing::TestParamInfo<SqpBudget>& info) { return info.param.name; });

}  // namespace

const flight::Trim& trim() {
  static const flight::Trim t = flight::wings_level_trim(50.0);
  return t;
}

std::unique_ptr<Solver> trimmed_solver() {
  auto solver = std::make_unique<Solver>();
  const double speed = trim().state[flight::StateIndex::v];
  for (int k = 0; k <= N; ++k) {
    State x = trim().state;
    x[flight::StateIndex::p] = speed * ::aircraft::Model::dt * k;
    solver->set_x_ref(k, x);
    solver->set_state_guess(k, x);
    if (k < N) solver->set_control_guess(k, trim().control);
  }
  return solver;
}

State perturbed_trim() {
  State x = trim().state;
  const double c = std::cos(10.0 * M_PI / 180.0), s = std::sin(10.0 * M_PI / 180.0);
  for (int i = 0; i < 3; ++i) {
    const double e2 = x[flight::StateIndex::e2 + i], e3 = x[flight::StateIndex::e3 + i];
    x[flight::StateIndex::e2 + i] = c * e2 + s * e3;
    x[flight::StateIndex::e3 + i] = -s * e2 + c * e3;
  }
  x[flight::StateIndex::v] += 2.0;
  x[flight::StateIndex::omega + 1] = 0.05;
  return x;
}

void closed_loop_step(Solver& solver, State& x, double& t) {
  static const flight::AircraftPlant plant;
  const double dt = ::aircraft::Model::dt;
  Control u{};
  ASSERT_EQ(solver.preparation(), Status::success);
  ASSERT_EQ(solver.feedback(x, u), Status::success);
  x = plant.advance(x, u, t, dt, [](double) { return flight::Vec3{10.0, 10.0, 10.0}; });
  t += dt;
  solver.shift();
  for (int k = 0; k <= N; ++k) {
    State r = solver.x_ref(k);
    r[flight::StateIndex::p] += trim().state[flight::StateIndex::v] * dt;
    solver.set_x_ref(k, r);
  }
}

void expect_applicable(const Control& u, const std::array<double, 3>& du_max, const std::string& where) {
  // The QP's bounds hold to its inequality tolerance.
  constexpr double slack = 1e-6;
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(std::isfinite(u[i])) << where << ": rate " << i;
    EXPECT_LE(std::abs(u[i]), du_max[i] + slack) << where << ": rate " << i;
  }
  EXPECT_TRUE(std::isfinite(u[3])) << where << ": thrust";
  EXPECT_GE(u[3], -slack) << where << ": thrust";
  EXPECT_LE(u[3], 1.0 + slack) << where << ": thrust";
}

}  // namespace fault_matrix
