// Sensitivities [Sx Su] of every integrator against central finite differences of the same
// integrator (same warm start for every perturbed call), on the nonlinear pendulum.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "ocpgen/integrators/integrator.hpp"
#include "pendulum.hpp"

namespace {

using ocpgen::IntegratorKind;
using ocpgen::Status;

template <class M>
void expect_sensitivities_match_finite_differences() {
  constexpr int nx = M::nx, nu = M::nu;
  const std::array<double, nx> x{0.7, -1.3};
  const std::array<double, nu> u{2.5};
  const std::array<double, M::np> p = M::default_parameters;
  auto integrator = std::make_unique<ocpgen::Integrator<M>>();
  std::array<double, nx> x_next{};
  std::array<double, nx * nx> Sx{};
  std::array<double, nx * nu> Su{};
  // Two calls: the second is warm-started at the first's stages, as in RTI.
  ASSERT_EQ(integrator->integrate(x.data(), u.data(), p.data(), x_next.data(), nullptr, nullptr),
            Status::success);
  ASSERT_EQ(
      integrator->integrate(x.data(), u.data(), p.data(), x_next.data(), Sx.data(), Su.data()),
      Status::success);

  const double delta = 1e-6;
  double worst = 0.0, scale = 0.0;
  auto perturbed = [&](const std::array<double, nx>& xp, const std::array<double, nu>& up) {
    auto copy = std::make_unique<ocpgen::Integrator<M>>(*integrator);
    std::array<double, nx> out{};
    EXPECT_EQ(copy->integrate(xp.data(), up.data(), p.data(), out.data(), nullptr, nullptr),
              Status::success);
    return out;
  };
  for (int j = 0; j < nx + nu; ++j) {
    auto xp = x, xm = x;
    auto up = u, um = u;
    if (j < nx) {
      xp[j] += delta;
      xm[j] -= delta;
    } else {
      up[j - nx] += delta;
      um[j - nx] -= delta;
    }
    const auto fp = perturbed(xp, up), fm = perturbed(xm, um);
    for (int i = 0; i < nx; ++i) {
      const double fd = (fp[i] - fm[i]) / (2.0 * delta);
      const double exact = j < nx ? Sx[j * nx + i] : Su[(j - nx) * nx + i];
      worst = std::max(worst, std::abs(fd - exact));
      scale = std::max(scale, std::abs(exact));
    }
  }
  EXPECT_GT(scale, 0.1);  // the sensitivities are not trivially zero
  EXPECT_LT(worst / scale, 1e-6) << "max abs error " << worst;
}

TEST(IntegratorSensitivity, Erk4MatchesFiniteDifferences) {
  expect_sensitivities_match_finite_differences<
      test_models::Pendulum<IntegratorKind::explicit_rk4, 4, 3>>();
}

TEST(IntegratorSensitivity, RadauMatchesFiniteDifferencesForEveryStageCount) {
  expect_sensitivities_match_finite_differences<
      test_models::Pendulum<IntegratorKind::radau_iia, 1, 2, 2>>();
  expect_sensitivities_match_finite_differences<
      test_models::Pendulum<IntegratorKind::radau_iia, 2, 2, 2>>();
  expect_sensitivities_match_finite_differences<
      test_models::Pendulum<IntegratorKind::radau_iia, 3, 1, 3>>();
}

TEST(IntegratorSensitivity, GaussLegendreMatchesFiniteDifferencesForEveryStageCount) {
  expect_sensitivities_match_finite_differences<
      test_models::Pendulum<IntegratorKind::gauss_legendre, 1, 2, 2>>();
  expect_sensitivities_match_finite_differences<
      test_models::Pendulum<IntegratorKind::gauss_legendre, 2, 2, 2>>();
  expect_sensitivities_match_finite_differences<
      test_models::Pendulum<IntegratorKind::gauss_legendre, 3, 1, 3>>();
}

TEST(IntegratorSensitivity, StateDoesNotDependOnWhetherSensitivitiesAreAsked) {
  using M = test_models::Pendulum<IntegratorKind::radau_iia, 2, 3, 2>;
  const std::array<double, 2> x{0.4, 0.1};
  const std::array<double, 1> u{-1.0};
  const auto p = M::default_parameters;
  ocpgen::Integrator<M> a, b;
  std::array<double, 2> xa{}, xb{};
  std::array<double, 4> Sx{};
  std::array<double, 2> Su{};
  ASSERT_EQ(a.integrate(x.data(), u.data(), p.data(), xa.data(), nullptr, nullptr),
            Status::success);
  ASSERT_EQ(b.integrate(x.data(), u.data(), p.data(), xb.data(), Sx.data(), Su.data()),
            Status::success);
  EXPECT_EQ(xa, xb);
}

TEST(IntegratorSensitivity, NonFiniteResultIsANumericalFailureAndTheNextCallRecovers) {
  using M = test_models::Pendulum<IntegratorKind::radau_iia, 2, 2, 2>;
  const std::array<double, 2> good{0.4, 0.1}, bad{NAN, 0.1};
  const std::array<double, 1> u{0.0};
  const auto p = M::default_parameters;
  ocpgen::Integrator<M> integrator;
  std::array<double, 2> x_next{};
  std::array<double, 4> Sx{};
  std::array<double, 2> Su{};
  EXPECT_EQ(
      integrator.integrate(bad.data(), u.data(), p.data(), x_next.data(), Sx.data(), Su.data()),
      Status::numerical_failure);
  EXPECT_EQ(
      integrator.integrate(good.data(), u.data(), p.data(), x_next.data(), Sx.data(), Su.data()),
      Status::success);
  EXPECT_TRUE(std::isfinite(x_next[0]) && std::isfinite(x_next[1]));

  using E = test_models::Pendulum<IntegratorKind::explicit_rk4, 4, 2>;
  ocpgen::Integrator<E> rk4;
  EXPECT_EQ(rk4.integrate(bad.data(), u.data(), p.data(), x_next.data(), nullptr, nullptr),
            Status::numerical_failure);
  EXPECT_EQ(rk4.integrate(good.data(), u.data(), p.data(), x_next.data(), nullptr, nullptr),
            Status::success);
}

}  // namespace
