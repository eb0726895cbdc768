// No allocation: this executable links the counting global operator new (tests/support)
// and asserts that preparation, feedback, shift and sqp allocate nothing, for every integrator.
// It also reports the solver object's size (all of its memory).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <memory>

#include "allocation_counter.hpp"
#include "ocpgen/rti/rti_with_sqp.hpp"
#include "oscillator.hpp"
#include "pendulum.hpp"
#include "speed_limit.hpp"

namespace {

using ocpgen::IntegratorKind;
using ocpgen::Status;

template <class M>
void expect_no_allocation(const char* name) {
  auto solver = std::make_unique<ocpgen::RtiWithSqp<M>>();  // the one allocation, before counting
  std::printf("sizeof(RtiSolver<%s>) = %zu bytes, with an SqpSolver %zu\n", name, sizeof(ocpgen::RtiSolver<M>), sizeof(ocpgen::RtiWithSqp<M>));
  std::array<double, M::nx> x{};
  x[0] = 0.3;
  std::array<double, M::nu> u{};
  const long before = ocpgen::testing::allocation_count();
  for (int step = 0; step < 5; ++step) {
    EXPECT_EQ(solver->preparation(), Status::success);
    EXPECT_EQ(solver->feedback(x, u), Status::success);
    solver->shift();
  }
  std::array<double, M::nx> bad = x;
  bad[0] = NAN;
  EXPECT_EQ(solver->feedback(bad, u), Status::nonfinite_input);  // the failure path as well
  EXPECT_NE(solver->sqp(x), Status::nonfinite_input);
  EXPECT_EQ(ocpgen::testing::allocation_count() - before, 0) << name;
}

TEST(RtiAllocation, NoAllocationWithErk4) {
  const long before = ocpgen::testing::allocation_count();
  auto probe = std::make_unique<int>(1);  // the counter is live
  EXPECT_EQ(ocpgen::testing::allocation_count() - before, 1);
  expect_no_allocation<test_models::Pendulum<IntegratorKind::explicit_rk4, 4, 2>>("pendulum, RK4");
  expect_no_allocation<test_models::Oscillator<IntegratorKind::explicit_rk4, 4, 2>>(
      "oscillator, RK4");
}

TEST(RtiAllocation, NoAllocationWithCollocation) {
  expect_no_allocation<test_models::Pendulum<IntegratorKind::radau_iia, 2, 2, 2>>(
      "pendulum, Radau IIA s=2");
  expect_no_allocation<test_models::Pendulum<IntegratorKind::gauss_legendre, 3, 1, 3>>(
      "pendulum, Gauss-Legendre s=3");
}

// The curvature safeguard's path: an SQP whose first QP with the path rows' curvature is
// nonconvex (lower multipliers of 10 on a row whose curvature is 2), so its blocks are projected
// (linalg/semidefinite_projection.hpp), then converges with the curvature.
TEST(RtiAllocation, NoAllocationOnTheCurvatureSafeguardsPath) {
  using M = test_models::SpeedLimit;
  auto solver = std::make_unique<ocpgen::RtiWithSqp<M>>();
  solver->sqp_options().hessian = ocpgen::nlp::HessianMode::constraint_curvature;
  solver->options().hessian = ocpgen::nlp::HessianMode::constraint_curvature;
  solver->sqp_options().tolerance = 1e-9;
  for (int k = 0; k < M::N; ++k) solver->multipliers().lam_lg[k](0) = 10.0;
  const std::array<double, M::nx> x0{0.0, 0.0};
  std::array<double, M::nu> u{};
  const long before = ocpgen::testing::allocation_count();
  EXPECT_EQ(solver->sqp(x0), Status::success);
  EXPECT_EQ(solver->preparation(), Status::success);
  EXPECT_EQ(solver->feedback(x0, u), Status::success);
  EXPECT_EQ(ocpgen::testing::allocation_count() - before, 0);
  EXPECT_EQ(solver->sqp_stats().curvature_projections, 1) << "the projection ran";
}

}  // namespace
