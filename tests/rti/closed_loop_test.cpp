// Closed loop: RTI (preparation, feedback, plant step, shift) stabilises the inverted pendulum
// from a large initial angle, every status zero, with either integrator; the plant is simulated
// by a finer RK4 than the controller's.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>

#include "ocpgen/rti/rti_solver.hpp"
#include "pendulum.hpp"

namespace {

using ocpgen::IntegratorKind;
using ocpgen::Status;

template <class M>
void expect_closed_loop_converges() {
  using Plant = test_models::Pendulum<IntegratorKind::explicit_rk4, 4, 20>;
  auto solver = std::make_unique<ocpgen::RtiSolver<M>>();
  ocpgen::Integrator<Plant> plant;
  std::array<double, 2> x{0.6, 0.0};
  std::array<double, 1> u{};
  double max_u = 0.0;
  for (int step = 0; step < 100; ++step) {  // 5 s
    ASSERT_EQ(solver->preparation(), Status::success) << "step " << step;
    ASSERT_EQ(solver->feedback(x, u), Status::success) << "step " << step;
    max_u = std::max(max_u, std::abs(u[0]));
    plant.integrate(x.data(), u.data(), Plant::default_parameters.data(), x.data(), nullptr,
                    nullptr);
    solver->shift();
  }
  EXPECT_LT(std::abs(x[0]), 1e-3);
  EXPECT_LT(std::abs(x[1]), 1e-3);
  EXPECT_LE(max_u, M::default_parameters[1] + 1e-6);  // the bound held
  EXPECT_GT(max_u, 5.0);                              // and the start needed a large control
  EXPECT_EQ(solver->stats().failures, 0);
}

TEST(RtiClosedLoop, Erk4ControllerStabilisesThePendulum) {
  expect_closed_loop_converges<test_models::Pendulum<IntegratorKind::explicit_rk4, 4, 2>>();
}

TEST(RtiClosedLoop, RadauControllerStabilisesThePendulum) {
  expect_closed_loop_converges<test_models::Pendulum<IntegratorKind::radau_iia, 2, 1, 2>>();
}

TEST(RtiClosedLoop, GaussLegendreControllerStabilisesThePendulum) {
  expect_closed_loop_converges<test_models::Pendulum<IntegratorKind::gauss_legendre, 2, 1, 2>>();
}

}  // namespace
