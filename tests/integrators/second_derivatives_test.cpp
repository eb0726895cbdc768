// The exact second derivatives of one shooting interval (integrators/second_derivatives.hpp)
// against central differences of the integrator's own first-order sensitivities, lambda' [Sx Su],
// on a pendulum curved in x and u (the ODE's Hessian has (x, u) cross terms), for RK4 and for
// both collocation families on the settled map.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "curved_pendulum.hpp"
#include "ocpgen/integrators/second_derivatives.hpp"
#include "ocpgen/integrators/settled.hpp"

namespace {

using ocpgen::IntegratorKind;

// Column j of d2(lambda' Phi)/dz2 is d/dz_j (lambda' [Sx Su]): central differences of settled
// sensitivities, h = 1e-5 (truncation 1e-10 against rounding 1e-16 / h).
template <class M>
std::array<double, (M::nx + M::nu) * (M::nx + M::nu)> differenced(const std::array<double, M::nx + M::nu>& z,
                                                                 const std::array<double, M::nx>& lambda) {
  constexpr int nx = M::nx, nu = M::nu, nz = nx + nu;
  const auto p = M::default_parameters;
  std::array<double, nz * nz> H{};
  for (int j = 0; j < nz; ++j) {
    const double h = 1e-5;
    for (const double side : {1.0, -1.0}) {
      std::array<double, nz> zj = z;
      zj[j] += side * h;
      ocpgen::Integrator<M> integrator;
      typename ocpgen::Integrator<M>::WarmStart warm;
      std::array<double, nx> x_next{};
      std::array<double, nx * nx> Sx{};
      std::array<double, nx * nu> Su{};
      EXPECT_EQ(ocpgen::integrate_settled<M>(integrator, warm, zj.data(), zj.data() + nx, p.data(), x_next.data()),
                ocpgen::Status::success);
      EXPECT_EQ(integrator.integrate(warm, zj.data(), zj.data() + nx, p.data(), x_next.data(), Sx.data(), Su.data()),
                ocpgen::Status::success);
      for (int c = 0; c < nz; ++c) {
        double g = 0.0;
        for (int r = 0; r < nx; ++r) g += lambda[r] * (c < nx ? Sx[r + c * nx] : Su[r + (c - nx) * nx]);
        H[c + j * nz] += side * g / (2.0 * h);
      }
    }
  }
  return H;
}

template <class M>
void expect_exact_matches_differences() {
  constexpr int nx = M::nx, nu = M::nu, nz = nx + nu;
  const std::array<double, nz> z{0.7, -0.4, 1.3};
  const std::array<double, nx> lambda{0.9, -1.7};
  const auto p = M::default_parameters;
  ocpgen::Integrator<M> integrator;
  typename ocpgen::Integrator<M>::WarmStart warm;
  ocpgen::integrator_detail::Block<M> H = ocpgen::integrator_detail::Block<M>::Zero();
  ASSERT_TRUE(ocpgen::add_dynamics_hessian<M>(integrator, warm, z.data(), z.data() + nx, p.data(), lambda.data(), H));
  const auto D = differenced<M>(z, lambda);
  double scale = 0.0;
  for (const double v : D) scale = std::max(scale, std::abs(v));
  ASSERT_GT(scale, 1e-3) << "the map is curved";
  for (int c = 0; c < nz; ++c) {
    for (int r = 0; r < nz; ++r) EXPECT_NEAR(H(r, c), D[r + c * nz], 1e-7 * scale) << r << ", " << c;
  }
  EXPECT_LT((H - H.transpose()).cwiseAbs().maxCoeff(), 1e-13 * scale);
  (void)nu;
}

TEST(IntegratorSecondDerivatives, Rk4MatchesDifferencedSensitivities) {
  expect_exact_matches_differences<ipopt_test_models::CurvedPendulum<IntegratorKind::explicit_rk4>>();
}

TEST(IntegratorSecondDerivatives, RadauMatchesDifferencedSensitivitiesOnTheSettledMap) {
  expect_exact_matches_differences<ipopt_test_models::CurvedPendulum<IntegratorKind::radau_iia>>();
}

TEST(IntegratorSecondDerivatives, GaussLegendreMatchesDifferencedSensitivitiesOnTheSettledMap) {
  expect_exact_matches_differences<ipopt_test_models::CurvedPendulum<IntegratorKind::gauss_legendre>>();
}

}  // namespace
