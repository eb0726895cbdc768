// The path rows' curvature in the QP Hessian (nlp/hessian.hpp) on a double integrator tracking a
// speed beyond its soft limit (speed_limit.hpp): Gauss-Newton, whose Hessian misses 2 W of the
// Lagrangian's curvature in v, stalls; with the curvature the SQP converges in a few steps to a
// point that is stationary for the penalised single-shooting cost (checked by finite differences,
// independently of the solver). A bad dual iterate makes the QP nonconvex, or its curvature not
// finite: the safeguard (projection, Gauss-Newton) takes that iteration and the SQP converges.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "control_gradient.hpp"
#include "ocpgen/rti/rti_with_sqp.hpp"
#include "speed_limit.hpp"

namespace {

using M = test_models::SpeedLimit;
using ocpgen::Status;
static_assert(ocpgen::HasSecondDerivatives<M>);

constexpr std::array<double, M::nx> x0{0.0, 0.0};

std::unique_ptr<ocpgen::RtiWithSqp<M>> solver_with(bool curvature, int max_iterations) {
  auto solver = std::make_unique<ocpgen::RtiWithSqp<M>>();
  solver->sqp_options().hessian = curvature ? ocpgen::nlp::HessianMode::constraint_curvature : ocpgen::nlp::HessianMode::gauss_newton;
  solver->sqp_options().max_iterations = max_iterations;
  solver->sqp_options().tolerance = 1e-9;
  return solver;
}

// The NLP's cost with the slacks at their optimum, as a function of the controls alone: the
// double integrator's speed is v_{k+1} = v_k + dt u_k exactly.
double penalised_cost(const std::vector<double>& u) {
  const double vref = M::default_parameters[0], W = M::default_parameters[1];
  double v = x0[1], cost = 0.0;
  for (int k = 0; k < M::N; ++k) {
    const double excess = std::max(0.0, v * v - 1.0);
    cost += 0.5 * M::w_v * (v - vref) * (v - vref) + 0.5 * M::w_u * u[k] * u[k] + W * excess +
            0.5 * M::slack_l2 * excess * excess;
    v += M::dt * u[k];
  }
  return cost + 0.5 * M::w_v * (v - vref) * (v - vref);
}

double largest_cost_gradient(const ocpgen::RtiWithSqp<M>& solver) {
  std::vector<double> u(M::N);
  for (int k = 0; k < M::N; ++k) u[k] = solver.control(k)[0];
  return rti_test::largest_control_gradient(u, penalised_cost);
}

TEST(RtiConstraintCurvature, ConvergesInAFewStepsWhereGaussNewtonStalls) {
  // Measured: Gauss-Newton's residual falls to 6e-6 in 20 iterations and then wanders between
  // 3e-6 and 1e-5 (steps 1 and 1/2) for the remaining 180 of 200.
  auto gauss_newton = solver_with(false, 100);
  EXPECT_EQ(gauss_newton->sqp(x0), Status::max_iterations);
  EXPECT_GT(gauss_newton->sqp_stats().kkt_residual, 1e-7);
  EXPECT_EQ(gauss_newton->sqp_stats().curvature_steps, 0);

  // Measured: 5 iterations to KKT 1.5e-10 (one step at a time: 3, 1.4, 0.12, 7e-4, 1.5e-10,
  // quadratic once the multipliers are at W); the first two without curvature (the row's linear
  // part at v = 0 is zero, and so are its first multipliers).
  auto exact = solver_with(true, 100);
  ASSERT_EQ(exact->sqp(x0), Status::success) << "KKT " << exact->sqp_stats().kkt_residual;
  std::printf("Gauss-Newton: %d iterations, KKT %.2e; with curvature: %d iterations (%d with it), KKT %.2e\n",
              gauss_newton->sqp_stats().iterations, gauss_newton->sqp_stats().kkt_residual,
              exact->sqp_stats().iterations, exact->sqp_stats().curvature_steps, exact->sqp_stats().kkt_residual);
  EXPECT_LE(exact->sqp_stats().iterations, 7);
  EXPECT_GE(exact->sqp_stats().curvature_steps, 2);
  EXPECT_EQ(exact->sqp_stats().curvature_fallbacks, 0);
  EXPECT_LT(largest_cost_gradient(*exact), 1e-6);
  // The rows are beyond their limit, their multipliers at the L1 weight plus the L2 part.
  for (int k = 2; k < M::N; ++k) {
    const double h = exact->constraint_values(k)[0];
    EXPECT_GT(h, 1.5) << "node " << k;
    EXPECT_NEAR(exact->multipliers().lam_ug[k](0), M::default_parameters[1] + M::slack_l2 * (h - 1.0), 1e-8)
        << "node " << k;
  }
}

TEST(RtiConstraintCurvature, ANonconvexQpIsSolvedAgainWithItsIndefiniteBlocksProjected) {
  // Lower multipliers of 10 on the never-binding lower side -1 <= v^2 add -20 to the curvature
  // in v (against w_v = 1): the first QP is nonconvex and its Riccati factorisation fails; with
  // v's eigenvalue projected to 0 it is solved.
  auto solver = solver_with(true, 100);
  for (int k = 0; k < M::N; ++k) solver->multipliers().lam_lg[k](0) = 10.0;
  ASSERT_EQ(solver->sqp(x0), Status::success) << "KKT " << solver->sqp_stats().kkt_residual;
  EXPECT_EQ(solver->sqp_stats().curvature_projections, 1);
  EXPECT_EQ(solver->sqp_stats().curvature_fallbacks, 0);
  EXPECT_LE(solver->sqp_stats().iterations, 7);
  EXPECT_LT(largest_cost_gradient(*solver), 1e-6);
}

TEST(RtiConstraintCurvature, ANonFiniteCurvatureFallsBackToGaussNewtonForThatIteration) {
  auto solver = solver_with(true, 100);
  solver->multipliers().lam_ug[3](0) = NAN;
  ASSERT_EQ(solver->sqp(x0), Status::success) << "KKT " << solver->sqp_stats().kkt_residual;
  EXPECT_EQ(solver->sqp_stats().curvature_fallbacks, 1);
  EXPECT_LE(solver->sqp_stats().iterations, 7);
  EXPECT_LT(largest_cost_gradient(*solver), 1e-6);
}

TEST(RtiConstraintCurvature, AddsTheMultiplierWeightedRowHessiansOnlyWhenAsked) {
  // h = v^2: d2h/dv2 = 2, weighted by lam_u - lam_l in the QP's sign convention.
  for (const bool curvature : {false, true}) {
    auto solver = std::make_unique<ocpgen::RtiWithSqp<M>>();
    EXPECT_EQ(solver->options().hessian, ocpgen::nlp::HessianMode::gauss_newton) << "off by default for the RTI";
    solver->options().hessian = curvature ? ocpgen::nlp::HessianMode::constraint_curvature : ocpgen::nlp::HessianMode::gauss_newton;
    for (int k = 0; k < M::N; ++k) {
      solver->multipliers().lam_ug[k](0) = 0.75;
      solver->multipliers().lam_lg[k](0) = 0.25;
    }
    ASSERT_EQ(solver->preparation(), Status::success);
    for (int k = 0; k < M::N; ++k) {
      EXPECT_DOUBLE_EQ(solver->qp().Q[k](1, 1), M::w_v + (curvature ? 2.0 * 0.5 : 0.0)) << "node " << k;
      EXPECT_DOUBLE_EQ(solver->qp().Q[k](0, 0), 0.0);
      EXPECT_DOUBLE_EQ(solver->qp().R[k](0, 0), M::w_u);
    }
  }
}

}  // namespace
