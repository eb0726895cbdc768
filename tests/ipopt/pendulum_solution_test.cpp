// The reference on a nonlinear OCP with active bounds, an active hard nonlinear row and soft rows
// that end up violated: the solution's slacks are the violations, hard rows hold, the shooting
// nodes are joined by the runtime integrator itself, and a warm start saves iterations.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <ocpgen/integrators/integrator.hpp>
#include <ocpgen_reference/solve.hpp>

#include "models/pendulum.hpp"

namespace {

using ipopt_test_models::Pendulum;
using ocpgen::IntegratorKind;
namespace ref = ocpgen::reference;
constexpr std::array<double, 2> x0{0.1, 0.0};

template <class M>
const ref::Solution<M>& solved() {
  static const ref::Solution<M> solution = ref::solve<M>(x0, ref::default_parameters<M>());
  return solution;
}

TEST(PendulumSolution, Converges) {
  const auto& s = solved<Pendulum<>>();
  EXPECT_TRUE(s.converged) << s.status_name;
  EXPECT_GT(s.iterations, 0);
  EXPECT_GT(s.cpu_time, 0.0);
}

TEST(PendulumSolution, StageSlacksAreTheViolationsOfTheSoftRow) {
  using M = Pendulum<>;
  const auto& s = solved<M>();
  ASSERT_TRUE(s.converged) << s.status_name;
  double largest = 0.0;
  for (int k = 0; k < M::N; ++k) {
    const double omega = s.x[k][1];
    EXPECT_NEAR(s.su[k][0], std::max(0.0, omega - M::omega_soft), 1e-7) << "node " << k;
    EXPECT_NEAR(s.sl[k][0], std::max(0.0, -M::omega_soft - omega), 1e-7) << "node " << k;
    EXPECT_GE(std::min(s.sl[k][0], s.su[k][0]), -1e-12);
    largest = std::max({largest, s.sl[k][0], s.su[k][0]});
  }
  EXPECT_GT(largest, 1e-2) << "the soft row should end up violated";
}

TEST(PendulumSolution, TerminalSlackRelaxesOnlyTheBoundedSide) {
  using M = Pendulum<>;
  const auto& s = solved<M>();
  ASSERT_TRUE(s.converged) << s.status_name;
  const double violation = std::cos(s.x[M::N][0]) - (-0.9);
  EXPECT_GT(violation, 1e-3) << "the terminal soft row should end up violated";
  EXPECT_NEAR(s.suN[0], violation, 1e-7);
  EXPECT_EQ(s.slN[0], 0.0);  // the row has no lower bound, so its lower slack is fixed at zero
}

TEST(PendulumSolution, HardRowsAndBoundsHoldAndSomeAreActive) {
  using M = Pendulum<>;
  const auto& s = solved<M>();
  ASSERT_TRUE(s.converged) << s.status_name;
  int torque_active = 0, power_active = 0;
  for (int k = 0; k < M::N; ++k) {
    const double torque = s.u[k][0], power = torque * s.x[k][1];
    EXPECT_LE(std::abs(torque), 3.0 + 1e-8);
    EXPECT_LE(std::abs(power), M::power_max + 1e-8);
    EXPECT_LE(std::abs(s.x[k + 1][1]), 8.0 + 1e-8);
    torque_active += std::abs(torque) > 3.0 - 1e-6;
    power_active += std::abs(power) > M::power_max - 1e-6;
  }
  EXPECT_GT(torque_active, 0);
  EXPECT_GT(power_active, 0);
}

template <class M>
void expect_nodes_joined_by_the_runtime_integrator() {
  const auto& s = solved<M>();
  ASSERT_TRUE(s.converged) << s.status_name;
  EXPECT_NEAR(s.x[0][0], x0[0], 1e-12);
  EXPECT_NEAR(s.x[0][1], x0[1], 1e-12);
  for (int k = 0; k < M::N; ++k) {
    ocpgen::Integrator<M> integrator;
    std::array<double, 2> next{}, previous{};
    // Collocation: repeat until the Newton warm start has converged (the reference's Phi).
    for (int call = 0; call < 50; ++call) {
      previous = next;
      ASSERT_EQ(integrator.integrate(s.x[k].data(), s.u[k].data(), M::default_parameters.data(), next.data(),
                                     nullptr, nullptr),
                ocpgen::Status::success);
      if (M::integrator == IntegratorKind::explicit_rk4 || next == previous) break;
    }
    EXPECT_NEAR(next[0], s.x[k + 1][0], 1e-9) << "node " << k;
    EXPECT_NEAR(next[1], s.x[k + 1][1], 1e-9) << "node " << k;
  }
}

TEST(PendulumSolution, NodesAreJoinedByRk4) { expect_nodes_joined_by_the_runtime_integrator<Pendulum<>>(); }

TEST(PendulumSolution, NodesAreJoinedByRadau) {
  expect_nodes_joined_by_the_runtime_integrator<Pendulum<IntegratorKind::radau_iia>>();
}

TEST(PendulumSolution, WarmStartFromANeighbouringSolutionNeedsFewerIterations) {
  using M = Pendulum<>;
  const auto& previous = solved<M>();
  ASSERT_TRUE(previous.converged) << previous.status_name;
  const std::array<double, 2> moved{0.15, 0.05};
  const auto params = ref::default_parameters<M>();
  const auto cold = ref::solve<M>(moved, params);
  const auto warm = ref::solve<M>(moved, params, previous);
  ASSERT_TRUE(cold.converged) << cold.status_name;
  ASSERT_TRUE(warm.converged) << warm.status_name;
  EXPECT_NEAR(warm.objective, cold.objective, 1e-8 * cold.objective);
  EXPECT_LT(warm.iterations, cold.iterations) << "cold " << cold.iterations << ", warm " << warm.iterations;
}

TEST(PendulumSolution, WarmStartAtTheSolutionConvergesAtOnce) {
  using M = Pendulum<>;
  const auto& previous = solved<M>();
  ASSERT_TRUE(previous.converged) << previous.status_name;
  const auto again = ref::solve<M>(x0, ref::default_parameters<M>(), previous);
  ASSERT_TRUE(again.converged) << again.status_name;
  EXPECT_LE(again.iterations, 3);
  EXPECT_NEAR(again.objective, previous.objective, 1e-9 * previous.objective);
}

}  // namespace
