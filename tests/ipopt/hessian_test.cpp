// The finite-difference Hessian of the Lagrangian (Options::hessian): Ipopt's second-order
// derivative checker accepts it, and it reaches the limited-memory optimum in fewer iterations.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <ocpgen_reference/solve.hpp>

#include "models/double_integrator.hpp"
#include "models/pendulum.hpp"

namespace {

using ipopt_test_models::Pendulum;
using ocpgen::IntegratorKind;
namespace ref = ocpgen::reference;
constexpr std::array<double, 2> x0{0.1, 0.0};

ref::Options finite_difference() {
  ref::Options o;
  o.hessian = ref::Hessian::finite_difference;
  return o;
}

// Ipopt's second-order check takes one Hessian per constraint row: a short horizon keeps it fast.
template <IntegratorKind kind>
void expect_no_second_order_errors() {
  using M = Pendulum<kind, 6>;
  const auto params = ref::default_parameters<M>();
  const auto solution = ref::solve<M>(x0, params, finite_difference());
  ASSERT_TRUE(solution.converged) << solution.status_name;
  const ref::Guess<M> optimum{solution.x, solution.u};
  for (const double radius : {1e-3, 0.3}) {
    const auto check =
        ref::check_derivatives<M>(x0, params, optimum, {.radius = radius, .second_order = true});
    EXPECT_EQ(check.errors, 0) << "radius " << radius << "\n" << check.log;
    EXPECT_NE(check.log.find("for second derivatives"), std::string::npos) << check.log;
  }
}

TEST(FiniteDifferenceHessian, SecondOrderCheckerFindsNoErrorsWithRk4) {
  expect_no_second_order_errors<IntegratorKind::explicit_rk4>();
}

TEST(FiniteDifferenceHessian, SecondOrderCheckerFindsNoErrorsWithGaussLegendre) {
  expect_no_second_order_errors<IntegratorKind::gauss_legendre>();
}

template <class M>
void expect_same_optimum_in_fewer_iterations() {
  const auto params = ref::default_parameters<M>();
  const auto lbfgs = ref::solve<M>(x0, params);
  const auto newton = ref::solve<M>(x0, params, finite_difference());
  ASSERT_TRUE(lbfgs.converged) << lbfgs.status_name;
  ASSERT_TRUE(newton.converged) << newton.status_name;
  EXPECT_NEAR(newton.objective, lbfgs.objective, 1e-10 * lbfgs.objective);
  double largest = 0.0;
  for (int k = 0; k < M::N; ++k) {
    largest = std::max(largest, std::abs(newton.u[k][0] - lbfgs.u[k][0]));
    for (int i = 0; i < M::nx; ++i)
      largest = std::max(largest, std::abs(newton.x[k + 1][i] - lbfgs.x[k + 1][i]));
  }
  EXPECT_LT(largest, 1e-7);
  EXPECT_LT(newton.iterations, lbfgs.iterations);
}

TEST(FiniteDifferenceHessian, SameOptimumAsLimitedMemoryWithRk4) {
  expect_same_optimum_in_fewer_iterations<Pendulum<IntegratorKind::explicit_rk4>>();
}

TEST(FiniteDifferenceHessian, SameOptimumAsLimitedMemoryWithRadau) {
  expect_same_optimum_in_fewer_iterations<Pendulum<IntegratorKind::radau_iia>>();
}

// The Lagrangian of an LQ problem is quadratic, so central differences are exact up to rounding
// and Ipopt's first Newton step lands on the optimum.
TEST(FiniteDifferenceHessian, SolvesTheLinearQuadraticProblemInOneStep) {
  using M = ipopt_test_models::DoubleIntegrator<IntegratorKind::explicit_rk4>;
  const auto solution = ref::solve<M>({1.0, -0.5}, ref::default_parameters<M>(), finite_difference());
  ASSERT_TRUE(solution.converged) << solution.status_name;
  EXPECT_LE(solution.iterations, 1);
}

}  // namespace
