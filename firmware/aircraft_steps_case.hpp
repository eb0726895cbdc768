#pragma once
// The RTI run that the firmware image and its host twin (tests/firmware) both make, so that their
// controls can be compared number for number: the model's default reference (wings level at
// 50 m/s) moving along +x, the reference as the initial guess, and a measured state 2 m below and
// 1 m/s to the side of it, so that the first QPs have work to do. After each feedback the next
// measurement is the plan's predicted state: no plant model is needed on either side.
// The solver is the committed double one (aircraft) unless the build names another generated from
// the same model: OCPGEN_STEPS_SOLVER (its namespace) and OCPGEN_STEPS_HEADER (its solver header),
// as the float image and its host twin do (aircraft_f, PRECISION float).
#if defined(OCPGEN_STEPS_SOLVER)
#include OCPGEN_STEPS_HEADER
namespace steps_solver = OCPGEN_STEPS_SOLVER;
#else
#include <aircraft_solver.hpp>
namespace steps_solver = aircraft;
#endif

namespace firmware {
namespace aircraft = ::steps_solver;

inline constexpr int kSteps = 4;

inline void start_straight_and_level(aircraft::Solver& solver) noexcept {
  using State = aircraft::Solver::State;
  constexpr int N = aircraft::Model::N;
  const State trim = solver.x_ref(0);
  const auto speed = trim[aircraft::StateIndex::v];
  aircraft::Solver::Control u_guess{};
  u_guess[aircraft::ControlIndex::u4ref] = trim[aircraft::StateIndex::u4];
  for (int k = 0; k <= N; ++k) {
    State x = trim;
    x[aircraft::StateIndex::p] = speed * aircraft::Model::dt * k;
    solver.set_x_ref(k, x);
    solver.set_state_guess(k, x);
    if (k < N) solver.set_control_guess(k, u_guess);
  }
}

inline aircraft::Solver::State first_measurement(const aircraft::Solver& solver) noexcept {
  aircraft::Solver::State x0 = solver.state(0);
  x0[aircraft::StateIndex::p + 2] -= 2;  // 2 m low
  x0[aircraft::StateIndex::v + 1] += 1;  // 1 m/s sideways
  return x0;
}

// One line per step to `out` (a callable taking a step's result); `time` wraps a phase and
// returns what it measured (0 on the host).
struct StepResult {
  int step;
  ocpgen::Status preparation, feedback;
  int qp_iterations;
  aircraft::Solver::Control u0;
};

template <class Out, class Time>
void run_steps(aircraft::Solver& solver, Out&& out, Time&& time) noexcept {
  start_straight_and_level(solver);
  aircraft::Solver::State x0 = first_measurement(solver);
  for (int step = 0; step < kSteps; ++step) {
    StepResult r{step, ocpgen::Status::success, ocpgen::Status::success, 0, {}};
    time(0, [&] { r.preparation = solver.preparation(); });
    time(1, [&] { r.feedback = solver.feedback(x0, r.u0); });
    r.qp_iterations = solver.stats().qp_iterations;
    out(r);
    x0 = solver.state(1);
    solver.shift();
  }
}

}  // namespace firmware
