// Observed order of convergence of every integrator on the forced oscillator, whose flow is known
// in closed form: halving the step must divide the one-interval error by 2^order.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "ocpgen/integrators/integrator.hpp"
#include "oscillator.hpp"

namespace {

using ocpgen::IntegratorKind;

// omega * dt = 2, so the steps below are omega h = 0.5 and 0.25: large enough that the error of
// a sixth-order method stays well above round-off.
constexpr double omega = 10.0;

template <IntegratorKind kind, int stages, int steps>
double one_interval_error() {
  using M = test_models::Oscillator<kind, stages, steps, 1>;
  const std::array<double, 2> x{0.3, -2.0};
  const std::array<double, 1> u{7.0};
  const std::array<double, 2> p{omega, 0.0};
  ocpgen::Integrator<M> integrator;
  std::array<double, 2> x_next{};
  EXPECT_EQ(integrator.integrate(x.data(), u.data(), p.data(), x_next.data(), nullptr, nullptr),
            ocpgen::Status::success);
  const auto exact = M::exact_flow(x, u[0], omega, M::dt);
  return std::max(std::abs(x_next[0] - exact[0]), std::abs(x_next[1] - exact[1]) / omega);
}

template <IntegratorKind kind, int stages>
double observed_order() {
  return std::log2(one_interval_error<kind, stages, 4>() / one_interval_error<kind, stages, 8>());
}

TEST(IntegratorOrder, Erk4IsFourthOrder) {
  EXPECT_NEAR((observed_order<IntegratorKind::explicit_rk4, 4>()), 4.0, 0.3);
}

TEST(IntegratorOrder, GaussLegendreHasOrderTwiceTheStages) {
  EXPECT_NEAR((observed_order<IntegratorKind::gauss_legendre, 1>()), 2.0, 0.3);
  EXPECT_NEAR((observed_order<IntegratorKind::gauss_legendre, 2>()), 4.0, 0.3);
  EXPECT_NEAR((observed_order<IntegratorKind::gauss_legendre, 3>()), 6.0, 0.3);
}

TEST(IntegratorOrder, RadauIIAHasOrderTwiceTheStagesMinusOne) {
  EXPECT_NEAR((observed_order<IntegratorKind::radau_iia, 1>()), 1.0, 0.3);
  EXPECT_NEAR((observed_order<IntegratorKind::radau_iia, 2>()), 3.0, 0.3);
  EXPECT_NEAR((observed_order<IntegratorKind::radau_iia, 3>()), 5.0, 0.3);
}

}  // namespace
