// Failures: NaN in the measured state or in a parameter gives nonfinite_input and the safe
// control (the shifted previous plan's first control), keeps the iterate, and the next good call
// works normally.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>

#include "ocpgen/rti/rti_solver.hpp"
#include "pendulum.hpp"

namespace {

using ocpgen::Status;
using M = test_models::Pendulum<ocpgen::IntegratorKind::radau_iia, 2, 2, 2>;

// A solver that has run a few closed-loop steps, so its plan is non-trivial.
std::unique_ptr<ocpgen::RtiSolver<M>> running_solver(std::array<double, 2>& x) {
  auto solver = std::make_unique<ocpgen::RtiSolver<M>>();
  ocpgen::Integrator<M> plant;
  std::array<double, 1> u{};
  for (int step = 0; step < 3; ++step) {
    EXPECT_EQ(solver->preparation(), Status::success);
    EXPECT_EQ(solver->feedback(x, u), Status::success);
    plant.integrate(x.data(), u.data(), M::default_parameters.data(), x.data(), nullptr, nullptr);
    solver->shift();
  }
  return solver;
}

TEST(RtiFailure, NanStateGivesTheShiftedPlanAndTheNextCallRecovers) {
  std::array<double, 2> x{0.4, 0.0};
  auto solver = running_solver(x);
  ASSERT_EQ(solver->preparation(), Status::success);
  const auto plan_x = solver->state(3);
  const double safe = solver->control(0)[0];
  ASSERT_GT(std::abs(safe), 1e-3);
  std::array<double, 1> u{123.0};
  EXPECT_EQ(solver->feedback({NAN, x[1]}, u), Status::nonfinite_input);
  EXPECT_EQ(u[0], safe);
  EXPECT_EQ(solver->state(3), plan_x);  // the iterate is kept
  EXPECT_EQ(solver->stats().status, Status::nonfinite_input);
  EXPECT_EQ(solver->feedback(x, u), Status::success);  // the preparation is still valid
  EXPECT_TRUE(std::isfinite(u[0]));
  EXPECT_NE(u[0], safe);
}

TEST(RtiFailure, NanParameterGivesTheShiftedPlanAndTheNextCallRecovers) {
  std::array<double, 2> x{0.4, 0.0};
  auto solver = running_solver(x);
  const double safe = solver->control(0)[0];
  solver->parameters(5)[2] = NAN;
  std::array<double, 1> u{};
  EXPECT_EQ(solver->preparation(), Status::nonfinite_input);
  EXPECT_EQ(solver->feedback(x, u), Status::nonfinite_input);
  EXPECT_EQ(u[0], safe);
  solver->parameters(5)[2] = M::default_parameters[2];
  EXPECT_EQ(solver->preparation(), Status::success);
  EXPECT_EQ(solver->feedback(x, u), Status::success);
  EXPECT_TRUE(std::isfinite(u[0]));
}

TEST(RtiFailure, NonFiniteDynamicsAreANumericalFailureWithTheSafeControl) {
  std::array<double, 2> x{0.4, 0.0};
  auto solver = running_solver(x);
  const double safe = solver->control(0)[0];
  // Finite data whose dynamics overflow: f1 = a sin(theta) + u - d omega > DBL_MAX at node 2.
  // (a = 1e308 alone is not enough: the Radau IIA stages then converge to theta ~ 0, where f is
  // finite, since the method is L-stable; only rounding made that fail before.)
  const std::array<double, 1> u2 = solver->control(2);
  solver->parameters(2)[2] = 1.7e308;
  solver->set_control_guess(2, {1.7e308});
  std::array<double, 1> u{};
  EXPECT_EQ(solver->preparation(), Status::numerical_failure);
  EXPECT_EQ(solver->feedback(x, u), Status::numerical_failure);
  EXPECT_EQ(u[0], safe);
  solver->parameters(2)[2] = M::default_parameters[2];
  solver->set_control_guess(2, u2);
  EXPECT_EQ(solver->preparation(), Status::success);
  EXPECT_EQ(solver->feedback(x, u), Status::success);
}

// A plan whose linearisation keeps failing at finite data (here a control guess far outside its
// bounds at node 2, whose integration overflows) is kept once, with the safe control, and
// rebuilt from the measured state at the second feedback in a row (reseat_after_failures).
TEST(RtiFailure, APlanThatKeepsFailingIsRebuiltFromTheMeasuredState) {
  std::array<double, 2> x{0.4, 0.0};
  auto solver = running_solver(x);
  const double safe = solver->control(0)[0];
  solver->set_control_guess(2, {1.7e308});
  std::array<double, 1> u{};
  ASSERT_EQ(solver->preparation(), Status::numerical_failure);
  EXPECT_EQ(solver->feedback(x, u), Status::numerical_failure);
  EXPECT_EQ(u[0], safe);
  EXPECT_EQ(solver->stats().iterate_resets, 0);
  EXPECT_EQ(solver->feedback(x, u), Status::success);
  EXPECT_EQ(solver->stats().iterate_resets, 1);
  EXPECT_TRUE(std::isfinite(u[0]));
  EXPECT_LE(std::abs(solver->control(2)[0]), 8.0 + 1e-6) << "the rebuilt plan's controls are within bounds";
  solver->shift();
  EXPECT_EQ(solver->preparation(), Status::success);
  EXPECT_EQ(solver->feedback(x, u), Status::success);
}

TEST(RtiFailure, APlanIsNeverRebuiltWhenAskedNotTo) {
  std::array<double, 2> x{0.4, 0.0};
  auto solver = running_solver(x);
  solver->options().reseat_after_failures = 0;
  solver->set_control_guess(2, {1.7e308});
  std::array<double, 1> u{};
  for (int call = 0; call < 3; ++call) EXPECT_EQ(solver->feedback(x, u), Status::numerical_failure);
  EXPECT_EQ(solver->stats().iterate_resets, 0);
}

TEST(RtiFailure, InfeasibleQpGivesTheSafeControlAndTheIterateIsKept) {
  std::array<double, 2> x{0.4, 0.0};
  auto solver = running_solver(x);
  const double safe = solver->control(0)[0];
  const auto plan_u = solver->control(4);
  ASSERT_EQ(solver->preparation(), Status::success);
  std::array<double, 1> u{};
  // |omega| <= 6 at node 1 cannot hold from omega = 40 with |u| <= 8.
  const Status s = solver->feedback({0.4, 40.0}, u);
  EXPECT_NE(s, Status::success);
  EXPECT_EQ(u[0], safe);
  EXPECT_EQ(solver->control(4), plan_u);
  EXPECT_EQ(solver->preparation(), Status::success);
  EXPECT_EQ(solver->feedback(x, u), Status::success);
}

TEST(RtiFailure, CappedQpIsUsedInBoundedTimeModeOrRefusedOnRequest) {
  std::array<double, 2> x{0.4, 0.0};
  auto solver = running_solver(x);
  const double safe = solver->control(0)[0];
  solver->options().qp_max_iterations = 1;
  std::array<double, 1> u{};
  solver->options().accept_capped_qp = false;
  ASSERT_EQ(solver->preparation(), Status::success);
  EXPECT_EQ(solver->feedback(x, u), Status::max_iterations);
  EXPECT_EQ(u[0], safe);
  solver->options().accept_capped_qp = true;
  ASSERT_EQ(solver->preparation(), Status::success);
  EXPECT_EQ(solver->feedback(x, u), Status::max_iterations);
  EXPECT_NE(u[0], safe);  // the capped QP's iterate was used
  EXPECT_TRUE(std::isfinite(u[0]));
  EXPECT_EQ(solver->stats().qp_iterations, 1);
}

}  // namespace
