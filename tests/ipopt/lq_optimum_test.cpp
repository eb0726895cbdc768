// The reference solves a linear-quadratic OCP to the optimum the discrete Riccati recursion gives,
// with every integrator kind (all exact on the double integrator) and node-varying parameters.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <ocpgen_reference/solve.hpp>

#include "models/double_integrator.hpp"

namespace {

using ipopt_test_models::DoubleIntegrator;
using ocpgen::IntegratorKind;

// Stage weights vary along the horizon, so a parameter landing on the wrong node shows.
template <class M>
ocpgen::reference::Parameters<M> varying_weights() {
  ocpgen::reference::Parameters<M> p(M::N + 1);
  for (int k = 0; k <= M::N; ++k) p[k] = {1.0 + 0.1 * k, 0.5 + 0.02 * k, 0.1 + 0.01 * k};
  return p;
}

// The optimum of min sum 1/2 (x'Q_k x + r_k u^2) + 1/2 x_N' Q_N x_N, x_{k+1} = A x_k + B u_k:
// u_k = -K_k x_k with K_k, P_k from the backward Riccati recursion; V(x0) = 1/2 x0' P_0 x0.
template <class M>
struct RiccatiOptimum {
  std::array<Eigen::Vector2d, M::N + 1> x;
  std::array<double, M::N> u;
  Eigen::Matrix2d P0;
};

template <class M>
RiccatiOptimum<M> riccati(const Eigen::Vector2d& x0, const ocpgen::reference::Parameters<M>& p) {
  const double dt = M::dt;
  Eigen::Matrix2d A;
  A << 1.0, dt, 0.0, 1.0;
  const Eigen::Vector2d B(dt * dt / 2.0, dt);
  Eigen::Matrix2d P = Eigen::Vector2d(p[M::N][0], p[M::N][1]).asDiagonal();
  std::array<Eigen::RowVector2d, M::N> K;
  for (int k = M::N - 1; k >= 0; --k) {
    const Eigen::Matrix2d Q = Eigen::Vector2d(p[k][0] * dt, p[k][1] * dt).asDiagonal();
    const double R = p[k][2] * dt;
    K[k] = (B.transpose() * P * A) / (R + B.dot(P * B));
    P = Q + A.transpose() * P * (A - B * K[k]);
  }
  RiccatiOptimum<M> opt;
  opt.P0 = P;
  opt.x[0] = x0;
  for (int k = 0; k < M::N; ++k) {
    opt.u[k] = -K[k].dot(opt.x[k]);
    opt.x[k + 1] = A * opt.x[k] + B * opt.u[k];
  }
  return opt;
}

template <class M>
class LqOptimum : public ::testing::Test {};

using Kinds = ::testing::Types<DoubleIntegrator<IntegratorKind::explicit_rk4>,
                               DoubleIntegrator<IntegratorKind::gauss_legendre>,
                               DoubleIntegrator<IntegratorKind::radau_iia>>;
TYPED_TEST_SUITE(LqOptimum, Kinds);

TYPED_TEST(LqOptimum, PrimalOptimumMatchesRiccatiTo1e8) {
  using M = TypeParam;
  const std::array<double, 2> x0{1.0, -0.5};
  const auto params = varying_weights<M>();
  const auto solution = ocpgen::reference::solve<M>(x0, params);
  ASSERT_TRUE(solution.converged) << solution.status_name;

  const RiccatiOptimum<M> opt = riccati<M>(Eigen::Vector2d(x0[0], x0[1]), params);
  for (int k = 0; k <= M::N; ++k) {
    EXPECT_NEAR(solution.x[k][0], opt.x[k](0), 1e-8) << "node " << k;
    EXPECT_NEAR(solution.x[k][1], opt.x[k](1), 1e-8) << "node " << k;
  }
  for (int k = 0; k < M::N; ++k) EXPECT_NEAR(solution.u[k][0], opt.u[k], 1e-8) << "node " << k;
}

TYPED_TEST(LqOptimum, ObjectiveAndInitialMultiplierAreTheValueFunction) {
  using M = TypeParam;
  const std::array<double, 2> x0{-0.3, 0.8};
  const auto params = varying_weights<M>();
  const auto solution = ocpgen::reference::solve<M>(x0, params);
  ASSERT_TRUE(solution.converged) << solution.status_name;

  const Eigen::Vector2d x(x0[0], x0[1]);
  const RiccatiOptimum<M> opt = riccati<M>(x, params);
  const double value = 0.5 * x.dot(opt.P0 * x);
  EXPECT_NEAR(solution.objective, value, 1e-10 * value);
  // The row x_0 - x0 = 0 has multiplier pi_0 = -dV/dx0 = -P_0 x0 (Lagrangian f + lambda' g).
  const Eigen::Vector2d gradient = opt.P0 * x;
  EXPECT_NEAR(solution.pi[0][0], -gradient(0), 1e-6);
  EXPECT_NEAR(solution.pi[0][1], -gradient(1), 1e-6);
}

}  // namespace
