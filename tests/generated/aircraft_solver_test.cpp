// The generated aircraft solver as firmware uses it. This file is compiled with -fno-exceptions
// -fno-rtti and warnings as errors, so the generated code and the runtime need neither; the
// allocation counter replaces the global operator new for the whole executable.
#include <gtest/gtest.h>

#include <aircraft_solver.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "aircraft_plant.hpp"
#include "allocation_counter.hpp"
#include "trim.hpp"

namespace {

using ocpgen::Status;
using State = ::aircraft::Solver::State;
using Control = ::aircraft::Solver::Control;
using idx = flight::StateIndex;

static_assert(ocpgen::OcpModel<::aircraft::Model>);
static_assert(::aircraft::Model::nx == 22 && ::aircraft::Model::nu == 4 && ::aircraft::Model::N == 20);

// Trim at 50 m/s as the reference of every node, the trim as the initial guess, moving along +x.
void fly_straight_at_trim(::aircraft::Solver& solver, const flight::Trim& trim) {
  const double dt = ::aircraft::Model::dt;
  const double speed = trim.state[idx::v];
  for (int k = 0; k <= ::aircraft::Model::N; ++k) {
    State x = trim.state;
    x[idx::p] = speed * dt * k;
    solver.set_x_ref(k, x);
    solver.set_state_guess(k, x);
    if (k < ::aircraft::Model::N) solver.set_control_guess(k, trim.control);
  }
}

// Advances the reference by one sampling period, as a moving straight-line reference does.
void advance_reference(::aircraft::Solver& solver, double distance) {
  for (int k = 0; k <= ::aircraft::Model::N; ++k) {
    State x = solver.x_ref(k);
    x[idx::p] += distance;
    solver.set_x_ref(k, x);
  }
}

std::unique_ptr<::aircraft::Solver> make_solver() { return std::make_unique<::aircraft::Solver>(); }

TEST(GeneratedAircraftSolver, AllocatesNothingInPreparationFeedbackAndShift) {
  auto solver = make_solver();
  const flight::Trim trim = flight::wings_level_trim(50.0);
  fly_straight_at_trim(*solver, trim);
  std::printf("sizeof(aircraft::Solver) = %zu bytes\n", sizeof(::aircraft::Solver));
  Control u{};
  const long before = ocpgen::testing::allocation_count();
  for (int step = 0; step < 3; ++step) {
    EXPECT_EQ(solver->preparation(), Status::success);
    EXPECT_EQ(solver->feedback(trim.state, u), Status::success);
    solver->shift();
  }
  EXPECT_EQ(ocpgen::testing::allocation_count() - before, 0);
}

TEST(GeneratedAircraftSolver, NonFiniteStateGivesAStatusAndTheSafeControlThenRecovers) {
  auto solver = make_solver();
  const flight::Trim trim = flight::wings_level_trim(50.0);
  fly_straight_at_trim(*solver, trim);
  Control u{};
  ASSERT_EQ(solver->preparation(), Status::success);
  ASSERT_EQ(solver->feedback(trim.state, u), Status::success);
  solver->shift();
  const Control planned = solver->control(0);

  State bad = trim.state;
  bad[idx::omega] = std::numeric_limits<double>::quiet_NaN();
  ASSERT_EQ(solver->preparation(), Status::success);
  EXPECT_EQ(solver->feedback(bad, u), Status::nonfinite_input);
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(std::isfinite(u[i]));
    EXPECT_DOUBLE_EQ(u[i], planned[i]) << "the safe control is the plan's first control";
  }

  EXPECT_EQ(solver->feedback(trim.state, u), Status::success);
  for (double v : u) EXPECT_TRUE(std::isfinite(v));
}

// 20 s of straight-and-level flight from a trim perturbed in roll, pitch rate and speed, against
// the simulator's plant (true rotation matrix, adaptive integration): the aircraft returns to the
// reference and every status is zero.
TEST(GeneratedAircraftSolver, ConvergesToStraightAndLevelFlightFromAPerturbedTrim) {
  auto solver = make_solver();
  const flight::Trim trim = flight::wings_level_trim(50.0);
  fly_straight_at_trim(*solver, trim);
  const double dt = ::aircraft::Model::dt;
  const double speed = trim.state[idx::v];

  // Roll the trim by 10 degrees about e1, add 2 m/s and a pitch rate.
  State x = trim.state;
  const double c = std::cos(10.0 * M_PI / 180.0), s = std::sin(10.0 * M_PI / 180.0);
  for (int i = 0; i < 3; ++i) {
    const double e2 = x[idx::e2 + i], e3 = x[idx::e3 + i];
    x[idx::e2 + i] = c * e2 + s * e3;
    x[idx::e3 + i] = -s * e2 + c * e3;
  }
  x[idx::v] += 2.0;
  x[idx::omega + 1] = 0.05;

  const flight::AircraftPlant plant;
  const auto nominal_rates = [](double) { return flight::Vec3{10.0, 10.0, 10.0}; };
  Control u{};
  double t = 0.0;
  for (int step = 0; step < 40; ++step) {
    ASSERT_EQ(solver->preparation(), Status::success) << "step " << step;
    ASSERT_EQ(solver->feedback(x, u), Status::success) << "step " << step;
    x = plant.advance(x, u, t, dt, nominal_rates);
    t += dt;
    solver->shift();
    advance_reference(*solver, speed * dt);
  }
  const double x_expected = speed * t;
  EXPECT_NEAR(x[idx::p + 0], x_expected, 5.0);
  EXPECT_NEAR(x[idx::p + 1], 0.0, 1.0);
  EXPECT_NEAR(x[idx::p + 2], 0.0, 1.0);
  EXPECT_NEAR(x[idx::e3 + 2], 1.0, 0.01) << "wings level";
  EXPECT_NEAR(x[idx::v + 0], speed, 1.0);
}

}  // namespace
