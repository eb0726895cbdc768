// On a linear-quadratic problem one RTI step from any guess is the exact MPC solution: compared
// with the minimiser of the condensed least-squares problem built here independently (RK4's
// discrete map of a linear ODE written as the Taylor polynomial of the step matrix).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <memory>

#include "ocpgen/rti/rti_solver.hpp"
#include "oscillator.hpp"

namespace {

using M = test_models::Oscillator<ocpgen::IntegratorKind::explicit_rk4, 4, 2, 1, 10>;
constexpr int N = M::N;

struct Discrete {
  Eigen::Matrix2d A;
  Eigen::Vector2d B;
};

Discrete rk4_map(double w) {
  Eigen::Matrix2d Ac;
  Ac << 0.0, 1.0, -w * w, 0.0;
  const Eigen::Vector2d Bc(0.0, 1.0);
  const double h = M::dt / M::integrator_steps;
  const Eigen::Matrix2d Z = h * Ac, I = Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d step = I + Z + Z * Z / 2.0 + Z * Z * Z / 6.0 + Z * Z * Z * Z / 24.0;
  const Eigen::Vector2d step_u = h * (I + Z / 2.0 + Z * Z / 6.0 + Z * Z * Z / 24.0) * Bc;
  Discrete d{I, Eigen::Vector2d::Zero()};
  for (int s = 0; s < M::integrator_steps; ++s) {
    d.B = step * d.B + step_u;
    d.A = step * d.A;
  }
  return d;
}

// Controls minimising sum_k 1/2 |r_k|_W^2 + 1/2 |r_N|_WN^2 with x_k affine in the controls.
Eigen::VectorXd exact_mpc(const Eigen::Vector2d& x0, double w, double ref) {
  const Discrete d = rk4_map(w);
  std::array<double, 3> ws;
  std::array<double, 2> wN;
  M::stage_weights(nullptr, ws.data());
  M::terminal_weights(nullptr, wN.data());
  const int rows = 3 * N + 2;
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(rows, N);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(rows), W(rows);
  Eigen::MatrixXd Xu = Eigen::MatrixXd::Zero(2, N);  // x_k = Xa + Xu U
  Eigen::Vector2d Xa = x0;
  for (int k = 0; k <= N; ++k) {
    const int r0 = 3 * k;
    G.row(r0) = Xu.row(0);
    g(r0) = Xa(0) - ref;
    G.row(r0 + 1) = Xu.row(1);
    g(r0 + 1) = Xa(1);
    if (k == N) {
      W(r0) = wN[0];
      W(r0 + 1) = wN[1];
      break;
    }
    G(r0 + 2, k) = 1.0;
    W(r0) = ws[0];
    W(r0 + 1) = ws[1];
    W(r0 + 2) = ws[2];
    Xu = d.A * Xu;
    Xu.col(k) += d.B;
    Xa = d.A * Xa;
  }
  const Eigen::MatrixXd H = G.transpose() * W.asDiagonal() * G;
  return H.ldlt().solve(-G.transpose() * W.asDiagonal() * g);
}

TEST(RtiLinearQuadratic, OneStepFromAnyGuessIsTheExactMpcSolution) {
  auto solver = std::make_unique<ocpgen::RtiSolver<M>>();
  const double w = 1.3, ref = 0.4;
  for (int k = 0; k <= N; ++k) {
    solver->parameters(k) = {w, ref};
    solver->set_state_guess(k, {0.3 * k - 1.0, 2.0 - 0.1 * k});
    if (k < N) solver->set_control_guess(k, {k % 2 == 0 ? 3.0 : -1.0});
  }
  const std::array<double, 2> x0{1.5, -0.7};
  // The QP's own tolerance bounds the accuracy of the step: ask for more than the 1e-9 checked.
  auto& tol = solver->qp_options();
  tol.tol_stat = tol.tol_eq = tol.tol_ineq = tol.tol_comp = 1e-12;
  ASSERT_EQ(solver->preparation(), ocpgen::Status::success);
  std::array<double, 1> u0{};
  ASSERT_EQ(solver->feedback(x0, u0), ocpgen::Status::success);

  const Eigen::VectorXd U = exact_mpc(Eigen::Vector2d(x0[0], x0[1]), w, ref);
  ASSERT_GT(U.cwiseAbs().maxCoeff(), 0.1);  // a non-trivial solution
  EXPECT_NEAR(u0[0], U(0), 1e-9);
  const Discrete d = rk4_map(w);
  Eigen::Vector2d x(x0[0], x0[1]);
  for (int k = 0; k < N; ++k) {
    EXPECT_NEAR(solver->control(k)[0], U(k), 1e-9) << "k = " << k;
    EXPECT_NEAR(solver->state(k)[0], x(0), 1e-9) << "k = " << k;
    EXPECT_NEAR(solver->state(k)[1], x(1), 1e-9) << "k = " << k;
    x = d.A * x + d.B * U(k);
  }
  EXPECT_NEAR(solver->state(N)[0], x(0), 1e-9);
  EXPECT_NEAR(solver->state(N)[1], x(1), 1e-9);
  // The multiple-shooting iterate is now optimal: the KKT residual of the NLP vanishes.
  ASSERT_EQ(solver->preparation(), ocpgen::Status::success);
  EXPECT_LT(solver->kkt_residual(x0), 1e-9);
}

}  // namespace
