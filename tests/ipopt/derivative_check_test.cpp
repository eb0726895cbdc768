// Ipopt's derivative checker (derivative_test first-order) on the reference NLP: no errors on a
// correct model at several points and with explicit and implicit integrators, and errors on a
// model whose constraint Jacobian is wrong (so a pass means something).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <ocpgen_reference/solve.hpp>

#include "models/double_integrator.hpp"
#include "models/pendulum.hpp"

namespace {

using ipopt_test_models::Pendulum;
using ocpgen::IntegratorKind;
namespace ref = ocpgen::reference;

// A guess that swings: theta and omega along a growing oscillation, torque alternating.
template <class M>
ref::Guess<M> swinging_guess(double amplitude) {
  ref::Guess<M> g = ref::constant_guess<M>({0.0, 0.0});
  for (int k = 0; k <= M::N; ++k) {
    const double t = k * M::dt, a = amplitude * t / (M::N * M::dt);
    g.x[k] = {a * std::sin(3.0 * t), 3.0 * a * std::cos(3.0 * t)};
    if (k < M::N) g.u[k] = {2.5 * std::cos(3.0 * t)};
  }
  return g;
}

template <class M>
void expect_no_derivative_errors() {
  const std::array<double, 2> x0{0.1, 0.0};
  const auto params = ref::default_parameters<M>();
  for (const double amplitude : {0.0, 1.0, 3.0}) {
    const ref::DerivativeCheck check = ref::check_derivatives<M>(x0, params, swinging_guess<M>(amplitude));
    EXPECT_EQ(check.errors, 0) << "amplitude " << amplitude << "\n" << check.log;
  }
}

TEST(DerivativeCheck, PendulumWithRk4HasNoErrors) {
  expect_no_derivative_errors<Pendulum<IntegratorKind::explicit_rk4>>();
}

TEST(DerivativeCheck, PendulumWithRadauHasNoErrors) {
  expect_no_derivative_errors<Pendulum<IntegratorKind::radau_iia>>();
}

TEST(DerivativeCheck, PendulumWithGaussLegendreHasNoErrors) {
  expect_no_derivative_errors<Pendulum<IntegratorKind::gauss_legendre>>();
}

TEST(DerivativeCheck, NoErrorsAtThePendulumOptimum) {
  using M = Pendulum<>;
  const std::array<double, 2> x0{0.1, 0.0};
  const auto params = ref::default_parameters<M>();
  const auto solution = ref::solve<M>(x0, params);
  ASSERT_TRUE(solution.converged) << solution.status_name;
  const ref::DerivativeCheck check =
      ref::check_derivatives<M>(x0, params, ref::Guess<M>{solution.x, solution.u}, {.radius = 1e-3});
  EXPECT_EQ(check.errors, 0) << check.log;
}

TEST(DerivativeCheck, LinearQuadraticModelHasNoErrors) {
  using M = ipopt_test_models::DoubleIntegrator<IntegratorKind::explicit_rk4>;
  const auto check = ref::check_derivatives<M>({1.0, -0.5}, ref::default_parameters<M>(),
                                               ref::constant_guess<M>({1.0, -0.5}), {.radius = 1.0});
  EXPECT_EQ(check.errors, 0) << check.log;
}

TEST(DerivativeCheck, CatchesAWrongConstraintJacobian) {
  using M = ipopt_test_models::PendulumWithWrongJacobian;
  const ref::DerivativeCheck check =
      ref::check_derivatives<M>({0.1, 0.0}, ref::default_parameters<M>(), swinging_guess<M>(1.0));
  // Every node's power row is wrong in its torque column where omega is not zero.
  EXPECT_GE(check.errors, M::N / 2) << check.log;
}

}  // namespace
