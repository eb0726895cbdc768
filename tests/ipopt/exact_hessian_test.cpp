// The exact Hessian of the Lagrangian (Hessian::exact: model second derivatives, RK4's and
// collocation's second-order adjoints) on a pendulum curved in its ODE, residuals and rows: it
// equals the finite-difference Hessian, Ipopt's second-order checker accepts it and catches a
// wrong one, and Ipopt reaches the same optimum with it.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <ocpgen_reference/solve.hpp>

#include "hessian_agreement.hpp"
#include "models/curved_pendulum.hpp"
#include "models/pendulum.hpp"

namespace {

using ipopt_test_models::CurvedPendulum;
using ocpgen::IntegratorKind;
namespace ref = ocpgen::reference;
constexpr std::array<double, 2> x0{0.1, 0.0};

ref::Options with(ref::Hessian hessian) {
  ref::Options o;
  o.hessian = hessian;
  return o;
}

template <IntegratorKind kind>
void expect_exact_equals_finite_differences() {
  using M = CurvedPendulum<kind, 10>;
  const auto params = ref::default_parameters<M>();
  const auto optimum = ref::solve<M>(x0, params, with(ref::Hessian::exact));
  ASSERT_TRUE(optimum.converged) << optimum.status_name;
  const double largest = hessian_agreement::largest_relative_difference<M>(x0, params, optimum, 0.3, 2.0, 0.7);
  std::printf("largest relative difference exact - finite differences: %.2e\n", largest);
  EXPECT_LT(largest, 1e-7);
}

TEST(ExactHessian, EqualsFiniteDifferencesWithRk4) {
  expect_exact_equals_finite_differences<IntegratorKind::explicit_rk4>();
}

TEST(ExactHessian, EqualsFiniteDifferencesWithRadau) {
  expect_exact_equals_finite_differences<IntegratorKind::radau_iia>();
}

TEST(ExactHessian, EqualsFiniteDifferencesWithGaussLegendre) {
  expect_exact_equals_finite_differences<IntegratorKind::gauss_legendre>();
}

// Ipopt's second-order check takes one Hessian per constraint row: a short horizon keeps it fast.
// Checks M at the optimum of the (correct) curved pendulum with M's integrator and horizon.
template <class M>
int second_order_errors(const char* label) {
  const auto params = ref::default_parameters<M>();
  const auto solution =
      ref::solve<CurvedPendulum<M::integrator, M::N>>(x0, params, with(ref::Hessian::exact));
  EXPECT_TRUE(solution.converged) << solution.status_name;
  const ref::Guess<M> optimum{solution.x, solution.u};
  int errors = 0;
  for (const double radius : {1e-3, 0.3}) {
    const auto check = ref::check_derivatives<M>(
        x0, params, optimum, {.radius = radius, .second_order = true, .hessian = ref::Hessian::exact});
    EXPECT_NE(check.log.find("for second derivatives"), std::string::npos) << check.log;
    std::printf("%s, radius %g: %d errors\n", label, radius, check.errors);
    errors += check.errors;
  }
  return errors;
}

TEST(ExactHessian, SecondOrderCheckerFindsNoErrorsWithRk4) {
  EXPECT_EQ((second_order_errors<CurvedPendulum<IntegratorKind::explicit_rk4, 6>>("RK4")), 0);
}

TEST(ExactHessian, SecondOrderCheckerFindsNoErrorsWithRadau) {
  EXPECT_EQ((second_order_errors<CurvedPendulum<IntegratorKind::radau_iia, 6>>("Radau")), 0);
}

TEST(ExactHessian, SecondOrderCheckerCatchesAWrongOdeHessian) {
  using Wrong = ipopt_test_models::CurvedPendulumWithWrongHessian<IntegratorKind::explicit_rk4, 6>;
  EXPECT_GE(second_order_errors<Wrong>("wrong ODE Hessian"), 6);
}

template <IntegratorKind kind>
void expect_same_optimum_as_finite_differences() {
  using M = CurvedPendulum<kind>;
  const auto params = ref::default_parameters<M>();
  const auto fd = ref::solve<M>(x0, params, with(ref::Hessian::finite_difference));
  const auto exact = ref::solve<M>(x0, params, with(ref::Hessian::exact));
  const auto lbfgs = ref::solve<M>(x0, params, with(ref::Hessian::limited_memory));
  ASSERT_TRUE(fd.converged) << fd.status_name;
  ASSERT_TRUE(exact.converged) << exact.status_name;
  std::printf("iterations / CPU s: exact %d / %.3f, finite differences %d / %.3f, L-BFGS %d / %.3f (%s)\n",
              exact.iterations, exact.cpu_time, fd.iterations, fd.cpu_time, lbfgs.iterations, lbfgs.cpu_time,
              lbfgs.status_name.c_str());
  EXPECT_NEAR(exact.objective, fd.objective, 1e-10 * fd.objective);
  double largest = 0.0;
  for (int k = 0; k < M::N; ++k) {
    largest = std::max(largest, std::abs(exact.u[k][0] - fd.u[k][0]));
    for (int i = 0; i < M::nx; ++i) largest = std::max(largest, std::abs(exact.x[k + 1][i] - fd.x[k + 1][i]));
  }
  EXPECT_LT(largest, 1e-7);
  // The two Hessians differ by ~1e-10: Newton's iterates, and so the iteration counts, nearly agree.
  EXPECT_LE(std::abs(exact.iterations - fd.iterations), 2);
}

TEST(ExactHessian, SameOptimumAsFiniteDifferencesWithRk4) {
  expect_same_optimum_as_finite_differences<IntegratorKind::explicit_rk4>();
}

TEST(ExactHessian, SameOptimumAsFiniteDifferencesWithRadau) {
  expect_same_optimum_as_finite_differences<IntegratorKind::radau_iia>();
}

TEST(ExactHessian, AutomaticIsExactOnlyWhereTheModelHasSecondDerivatives) {
  using Curved = CurvedPendulum<>;
  using Plain = ipopt_test_models::Pendulum<>;
  EXPECT_EQ(ref::resolve_hessian<Curved>(ref::Hessian::automatic), ref::Hessian::exact);
  EXPECT_EQ(ref::resolve_hessian<Plain>(ref::Hessian::automatic), ref::Hessian::limited_memory);
  EXPECT_EQ(ref::resolve_hessian<Plain>(ref::Hessian::automatic, ref::Hessian::finite_difference),
            ref::Hessian::finite_difference);
  EXPECT_THROW(ref::resolve_hessian<Plain>(ref::Hessian::exact), std::invalid_argument);
  EXPECT_THROW(ref::solve<Plain>(x0, ref::default_parameters<Plain>(), with(ref::Hessian::exact)),
               std::invalid_argument);
}

}  // namespace
