// sqp() with the Lagrangian's Hessian (SqpOptions::hessian = exact, nlp/model_curvature.hpp) on the
// speed-limit double integrator of speed_limit.hpp given quadratic drag, v' = u - c v^2: the
// continuity multipliers then carry curvature that neither Gauss-Newton nor the path rows' term
// has (d2(pi' Phi)/dv2 ~ -2 c dt pi_v), which the exact option adds (the integrator's second-order
// adjoint, integrators/second_derivatives.hpp). Its SQP converges in fewer iterations than with the path rows'
// curvature alone, to the same point, and that point is stationary for the penalised
// single-shooting cost (finite differences through the runtime's own integrator).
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

struct DraggedSpeedLimit : test_models::SpeedLimit {
  static constexpr double drag = 0.5;
  static void ode(const double* x, const double* u, const double*, double* f) noexcept {
    f[0] = x[1];
    f[1] = u[0] - drag * x[1] * x[1];
  }
  static void ode_jacobian(const double* x, const double* u, const double* p, double* f, double* Jx,
                           double* Ju) noexcept {
    ode(x, u, p, f);
    Jx[0] = 0.0;
    Jx[1] = 0.0;
    Jx[2] = 1.0;
    Jx[3] = -2.0 * drag * x[1];
    Ju[0] = 0.0;
    Ju[1] = 1.0;
  }
  static void ode_forward(const double* x, const double* u, const double* p, const double* S, double* f,
                          double* dS) noexcept {
    ocpgen::testing::forward_through_jacobian<DraggedSpeedLimit>(x, u, p, S, f, dS);
  }
  static void ode_hessian(const double*, const double*, const double*, const double* c, double* H) noexcept {
    for (int i = 0; i < (nx + nu) * (nx + nu); ++i) H[i] = 0.0;
    H[1 * (nx + nu) + 1] = -2.0 * drag * c[1];
  }
};

using M = DraggedSpeedLimit;
static_assert(ocpgen::HasSecondDerivatives<M>);
constexpr std::array<double, M::nx> x0{0.0, 0.0};

std::unique_ptr<ocpgen::RtiWithSqp<M>> solved(bool exact) {
  auto solver = std::make_unique<ocpgen::RtiWithSqp<M>>();
  solver->sqp_options().hessian = exact ? ocpgen::nlp::HessianMode::exact : ocpgen::nlp::HessianMode::constraint_curvature;
  solver->sqp_options().max_iterations = 100;
  solver->sqp_options().tolerance = 1e-9;
  EXPECT_EQ(solver->sqp(x0), ocpgen::Status::success) << "exact " << exact << ", KKT " << solver->sqp_stats().kkt_residual;
  return solver;
}

// The NLP's cost with the slacks at their optimum as a function of the controls, the states
// integrated by the runtime's RK4 from x0.
double penalised_cost(const std::vector<double>& u) {
  const double vref = M::default_parameters[0], W = M::default_parameters[1];
  ocpgen::Integrator<M> integrator;
  std::array<double, M::nx> x = x0, next{};
  double cost = 0.0;
  for (int k = 0; k < M::N; ++k) {
    const double v = x[1], excess = std::max(0.0, v * v - 1.0);
    cost += 0.5 * M::w_v * (v - vref) * (v - vref) + 0.5 * M::w_u * u[k] * u[k] + W * excess +
            0.5 * M::slack_l2 * excess * excess;
    integrator.integrate(x.data(), &u[k], M::default_parameters.data(), next.data(), nullptr, nullptr);
    x = next;
  }
  return cost + 0.5 * M::w_v * (x[1] - vref) * (x[1] - vref);
}

TEST(RtiExactHessian, ConvergesInFewerIterationsToAStationaryPoint) {
  const auto path_rows = solved(false);
  const auto exact = solved(true);
  std::printf("path rows' curvature: %d iterations; Lagrangian Hessian: %d iterations (%d with it)\n",
              path_rows->sqp_stats().iterations, exact->sqp_stats().iterations, exact->sqp_stats().curvature_steps);
  EXPECT_LT(exact->sqp_stats().iterations, path_rows->sqp_stats().iterations);
  EXPECT_GT(exact->sqp_stats().curvature_steps, 0);
  std::vector<double> u(M::N);
  double apart = 0.0;
  for (int k = 0; k < M::N; ++k) {
    u[k] = exact->control(k)[0];
    apart = std::max(apart, std::abs(u[k] - path_rows->control(k)[0]));
  }
  EXPECT_LT(apart, 1e-7);
  EXPECT_LT(rti_test::largest_control_gradient(u, penalised_cost), 1e-6);
}

}  // namespace
