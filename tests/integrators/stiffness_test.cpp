// One large step on a stiff linear system (h lambda = -5000): L-stable Radau IIA damps the fast
// mode, Gauss-Legendre (A-stable only, |R(-inf)| = 1) carries it along almost undamped, while
// both integrate the slow mode accurately.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "ocpgen/integrators/integrator.hpp"
#include "stiff_linear.hpp"

namespace {

using ocpgen::IntegratorKind;

template <IntegratorKind kind, int stages>
std::array<double, 2> one_step() {
  using M = test_models::StiffLinear<kind, stages>;
  const std::array<double, 2> x{1.0, 1.0};
  const std::array<double, 1> u{0.0};
  const auto p = M::default_parameters;
  ocpgen::Integrator<M> integrator;
  std::array<double, 2> x_next{};
  EXPECT_EQ(integrator.integrate(x.data(), u.data(), p.data(), x_next.data(), nullptr, nullptr),
            ocpgen::Status::success);
  return x_next;
}

template <IntegratorKind kind, int stages>
void expect_fast_mode_amplitude(bool damped) {
  const auto x = one_step<kind, stages>();
  if (damped) {
    EXPECT_LT(std::abs(x[1]), 1e-3) << "stages " << stages;
  } else {
    EXPECT_GT(std::abs(x[1]), 0.9) << "stages " << stages;
  }
  EXPECT_NEAR(x[0], std::exp(-test_models::StiffLinear<kind, stages>::dt),
              stages == 1 ? 0.1 : 2e-3);
}

TEST(IntegratorStiffness, RadauIIADampsTheFastModeInOneStep) {
  expect_fast_mode_amplitude<IntegratorKind::radau_iia, 1>(true);
  expect_fast_mode_amplitude<IntegratorKind::radau_iia, 2>(true);
  expect_fast_mode_amplitude<IntegratorKind::radau_iia, 3>(true);
}

TEST(IntegratorStiffness, GaussLegendreCarriesTheFastModeAlong) {
  expect_fast_mode_amplitude<IntegratorKind::gauss_legendre, 1>(false);
  expect_fast_mode_amplitude<IntegratorKind::gauss_legendre, 2>(false);
  expect_fast_mode_amplitude<IntegratorKind::gauss_legendre, 3>(false);
}

}  // namespace
