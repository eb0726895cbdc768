// Full SQP on the nonlinear pendulum: converges fast to a KKT point, and that point is checked
// independently: the single-shooting cost of the plan is stationary (finite differences in the
// controls) and the shooting nodes are continuous.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "control_gradient.hpp"
#include "ocpgen/nlp/evaluation.hpp"
#include "ocpgen/rti/rti_with_sqp.hpp"
#include "pendulum.hpp"

namespace {

using ocpgen::Status;

// The least-squares cost of the plan u flown from x0 (single shooting), through the NLP's own
// value functions (nlp/evaluation.hpp).
template <class M>
double single_shooting_cost(const std::array<double, M::nx>& x0, std::vector<double> u) {
  ocpgen::Erk4<M> integrator;
  const auto p = M::default_parameters;
  std::array<double, M::nx> x = x0, next{};
  ocpgen::nlp::NlpValue v;
  for (int k = 0; k < M::N; ++k) {
    ocpgen::nlp::add_stage_value<M>(v, x.data(), &u[k], p.data());
    integrator.integrate(x.data(), &u[k], p.data(), next.data(), nullptr, nullptr);
    x = next;
  }
  ocpgen::nlp::add_terminal_value<M>(v, x.data(), p.data());
  return v.least_squares;
}

TEST(RtiSqp, ConvergesFastToAStationaryPointOfTheNonlinearProblem) {
  using M = test_models::Pendulum<ocpgen::IntegratorKind::explicit_rk4, 4, 2>;
  auto solver = std::make_unique<ocpgen::RtiWithSqp<M>>();
  const std::array<double, 2> x0{0.25, 0.0};  // far enough to be nonlinear, no bound active
  solver->sqp_options().tolerance = 1e-9;
  // One iteration per call, to watch the KKT residual of every iterate.
  solver->sqp_options().max_iterations = 1;
  std::vector<double> kkt;
  for (int it = 0; it < 25; ++it) {
    const Status s = solver->sqp(x0);
    kkt.push_back(solver->sqp_stats().kkt_residual);
    if (s == Status::success) break;
    ASSERT_EQ(s, Status::max_iterations) << "iteration " << it;
  }
  ASSERT_LT(kkt.back(), 1e-9);
  EXPECT_LE(kkt.size(), 12u);
  // Fast local convergence: the last steps contract the residual by a large factor.
  ASSERT_GE(kkt.size(), 3u);
  EXPECT_LT(kkt[kkt.size() - 1] / kkt[kkt.size() - 2], 0.1);
  EXPECT_LT(kkt[kkt.size() - 2] / kkt[kkt.size() - 3], 0.3);

  for (int k = 0; k < M::N; ++k) {
    EXPECT_LT(std::abs(solver->control(k)[0]), 8.0 - 1e-3);  // bounds inactive: unconstrained
    EXPECT_LT(solver->constraint_values(k)[0], 9.0);
  }
  std::vector<double> u(M::N);
  for (int k = 0; k < M::N; ++k) u[k] = solver->control(k)[0];
  EXPECT_LT(rti_test::largest_control_gradient(
                u, [&](const std::vector<double>& v) { return single_shooting_cost<M>(x0, v); }),
            1e-6);
  // And the plan is not the trivial one.
  EXPECT_GT(std::abs(u[0]), 1.0);
}

TEST(RtiSqp, ConvergesWithActiveBoundsAndSoftConstraintsUsingRadau) {
  using M = test_models::Pendulum<ocpgen::IntegratorKind::radau_iia, 2, 2, 2>;
  auto solver = std::make_unique<ocpgen::RtiWithSqp<M>>();
  for (int k = 0; k <= M::N; ++k) solver->parameters(k)[1] = 6.0;  // tighter |u| <= 6
  const std::array<double, 2> x0{0.5, 0.3};
  solver->sqp_options().tolerance = 1e-8;
  solver->sqp_options().max_iterations = 40;
  ASSERT_EQ(solver->sqp(x0), Status::success) << "kkt " << solver->sqp_stats().kkt_residual;
  EXPECT_LT(solver->sqp_stats().kkt_residual, 1e-8);
  EXPECT_NEAR(solver->control(0)[0], -6.0, 1e-6);    // the bound is active at the start
  EXPECT_LT(std::abs(solver->state(M::N)[0]), 0.5);  // 1 s horizon, saturated: partly back
}

// A clock that advances one second per reading (the solver reads it a few times per iteration).
double ticking_clock() noexcept {
  static double t = 0.0;
  return t += 1.0;
}

TEST(RtiSqp, StopsAtTheDeadlineWithTheBestIterateSoFar) {
  using M = test_models::Pendulum<ocpgen::IntegratorKind::explicit_rk4, 4, 2>;
  auto solver = std::make_unique<ocpgen::RtiWithSqp<M>>();
  solver->sqp_options().clock = ticking_clock;
  solver->sqp_options().time_budget = 8.5;  // a few iterations: the clock is read ~3 times each
  solver->sqp_options().tolerance = 1e-14;
  const std::array<double, 2> x0{0.25, 0.0};
  EXPECT_EQ(solver->sqp(x0), Status::deadline);
  EXPECT_GE(solver->sqp_stats().iterations, 1);
  EXPECT_LT(solver->sqp_stats().iterations, 5);
  EXPECT_GT(solver->sqp_stats().time, 0.0);
  EXPECT_TRUE(std::isfinite(solver->control(0)[0]));
  EXPECT_NE(solver->control(0)[0], 0.0);
}

}  // namespace
