// RtiOptions::qp_warm_start: the RTI's QP started from the shifted last solution reaches the QP
// solution the cold start reaches, in fewer interior-point iterations over a closed loop, starts
// cold where the iterate holds no solution, and leaves the IPM's own options as it found them
// (the SQP solves its QPs with the same solver).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>

#include "ocpgen/rti/rti_solver.hpp"
#include "pendulum.hpp"

namespace {

using ocpgen::RtiScheme;
using ocpgen::Status;
using Model = test_models::Pendulum<ocpgen::IntegratorKind::radau_iia, 2, 1, 2>;
using Plant = test_models::Pendulum<ocpgen::IntegratorKind::explicit_rk4, 4, 20>;
using Solver = ocpgen::RtiSolver<Model>;

struct LoopResult {
  long warm_iterations = 0, cold_iterations = 0;
  double max_control_difference = 0.0;
};

// The closed loop flown with the warm-started solver; at every step a copy of it, cold, answers
// the same feedback, so both QPs are the same QP.
LoopResult fly(RtiScheme scheme) {
  auto warm = std::make_unique<Solver>();
  auto cold = std::make_unique<Solver>();
  warm->options().scheme = scheme;
  warm->options().qp_warm_start = true;
  ocpgen::Integrator<Plant> plant;
  std::array<double, 2> x{0.6, 0.0};
  LoopResult r;
  for (int step = 0; step < 100; ++step) {
    // iterations of the step's QPs: the feedback's, or with the advanced step the preparation's
    const long warm_before = warm->stats().qp_iterations_total;
    EXPECT_EQ(warm->preparation(), Status::success) << "step " << step;
    *cold = *warm;
    cold->options().qp_warm_start = false;
    const long cold_before = cold->stats().qp_iterations_total;
    if (scheme == RtiScheme::advanced_step) {
      // the advanced-step QP is the preparation's: prepare the copy again, cold
      EXPECT_EQ(cold->preparation(), Status::success) << "step " << step;
    }
    std::array<double, 1> u{}, u_cold{};
    EXPECT_EQ(warm->feedback(x, u), Status::success) << "step " << step;
    EXPECT_EQ(cold->feedback(x, u_cold), Status::success) << "step " << step;
    if (step > 0) {
      r.warm_iterations += warm->stats().qp_iterations_total - warm_before;
      r.cold_iterations += cold->stats().qp_iterations_total - cold_before;
      r.max_control_difference = std::max(r.max_control_difference, std::abs(u[0] - u_cold[0]));
    }
    EXPECT_FALSE(warm->qp_options().warm_start) << "step " << step;
    plant.integrate(x.data(), u.data(), Plant::default_parameters.data(), x.data(), nullptr, nullptr);
    warm->shift();
  }
  EXPECT_LT(std::abs(x[0]), 1e-3);
  EXPECT_EQ(warm->stats().failures, 0);
  std::printf("QP iterations over steps 1..99: warm %ld, cold %ld; largest control difference %.3g\n",
              r.warm_iterations, r.cold_iterations, r.max_control_difference);
  return r;
}

TEST(RtiQpWarmStart, StandardSchemeReachesTheColdSolutionInFewerIterations) {
  const LoopResult r = fly(RtiScheme::standard);
  EXPECT_LT(r.max_control_difference, 1e-6);
  EXPECT_LT(r.warm_iterations, r.cold_iterations);
}

TEST(RtiQpWarmStart, AdvancedStepSchemeReachesTheColdSolutionInFewerIterations) {
  const LoopResult r = fly(RtiScheme::advanced_step);
  EXPECT_LT(r.max_control_difference, 1e-6);
  EXPECT_LT(r.warm_iterations, r.cold_iterations);
}

// The first QP and the first after a guess was set have no solution of this iterate to start from:
// they take the cold start's iterations exactly.
TEST(RtiQpWarmStart, StartsColdWithoutASolution) {
  auto warm = std::make_unique<Solver>();
  auto cold = std::make_unique<Solver>();
  warm->options().scheme = cold->options().scheme = RtiScheme::standard;
  warm->options().qp_warm_start = true;
  cold->options().qp_warm_start = false;
  const std::array<double, 2> x{0.4, 0.0};
  std::array<double, 1> u{};
  for (Solver* s : {warm.get(), cold.get()}) {
    ASSERT_EQ(s->preparation(), Status::success);
    ASSERT_EQ(s->feedback(x, u), Status::success);
  }
  EXPECT_EQ(warm->stats().qp_iterations, cold->stats().qp_iterations);
  for (Solver* s : {warm.get(), cold.get()}) {
    s->shift();
    s->set_state_guess(0, x);
    ASSERT_EQ(s->preparation(), Status::success);
    ASSERT_EQ(s->feedback(x, u), Status::success);
  }
  EXPECT_EQ(warm->stats().qp_iterations, cold->stats().qp_iterations);
}

}  // namespace
