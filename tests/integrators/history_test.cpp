// The collocation's result must not depend on its call history: a warm start only starts the
// Newton iteration. At the reference CLI trim example's optimum, node 15 (docs/reference.md), the
// aircraft's Radau IIA (2 stages, 3 steps, 2 iterations) used to return x_next 1e-4 apart cold and
// warm, and every third call failed a contraction test that rejected iterates already within 1e-8
// of the solution (docs/integrators.md, "History dependence").
#include <gtest/gtest.h>

#include <aircraft_model.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <utility>

#include "ocpgen/integrators/integrator.hpp"

namespace {

using M = aircraft::Model;
using ocpgen::Status;
using State = std::array<double, M::nx>;
using Control = std::array<double, M::nu>;

// Node 15 of `aircraft_reference --x0 <the docs' trim> -o trim.csv` (a rolling, side-slipping
// state with the ailerons and the elevator on their bounds).
constexpr State x15{277.52939280999954,   -85.3899973439149,     34.87236999565448,
                    24.8738512065851,     -25.481817365225254,   -15.002023261077643,
                    0.8705708128949986,   -0.48678603318039176,  -0.07129829561082562,
                    0.44015295198433513,  0.705883379758942,     0.5548757622677619,
                    -0.21976874780979966, -0.5144595636906861,   0.8288017283723554,
                    -0.6441859936689783,  0.19720905530312746,   -0.11195761903476442,
                    -24.7521313864763,    7.787054522765546,     29.999999999993022,
                    0.0013007076400414427};
constexpr Control u15{-9.999999999996138, -9.99999999999897, 2.137636536727421e-12,
                      2.484858497391173e-13};

// Far below the 1e-4 seen before and the integrator's own error (Erel ~ 1e-4), and well above the
// Newton tolerance's effect on x_next (measured 2e-10).
constexpr double same = 1e-8;

double max_difference(const double* a, const double* b, int n) {
  double d = 0.0;
  for (int i = 0; i < n; ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

struct Result {
  State x_next{};
  std::array<double, M::nx * M::nx> Sx{};
  std::array<double, M::nx * M::nu> Su{};
  Status status = Status::numerical_failure;
};

Result call(ocpgen::Integrator<M>& integrator, const State& x, const Control& u) {
  Result r;
  r.status = integrator.integrate(x.data(), u.data(), M::default_parameters.data(), r.x_next.data(),
                                  r.Sx.data(), r.Su.data());
  return r;
}

TEST(IntegratorHistory, RepeatedCallsAtTheTrimOptimumAgreeAndNeverFail) {
  auto integrator = std::make_unique<ocpgen::Integrator<M>>();
  const Result cold = call(*integrator, x15, u15);
  ASSERT_EQ(cold.status, Status::success);
  for (int k = 1; k < 9; ++k) {  // the failure came every third call
    const Result warm = call(*integrator, x15, u15);
    ASSERT_EQ(warm.status, Status::success) << "call " << k;
    EXPECT_LT(max_difference(warm.x_next.data(), cold.x_next.data(), M::nx), same) << "call " << k;
  }
}

TEST(IntegratorHistory, AnyWarmStartGivesTheColdResultAndItsSensitivities) {
  auto fresh = std::make_unique<ocpgen::Integrator<M>>();
  const Result cold = call(*fresh, x15, u15);
  ASSERT_EQ(cold.status, Status::success);
  // Warm starts from neighbouring states and controls, as between RTI iterations and for Ipopt's
  // finite differences; 0.3 rad/s and 2 deg are large steps for them.
  State x_near = x15;
  x_near[3] += 1.0;
  x_near[15] += 0.3;
  x_near[18] += 2.0;
  Control u_near = u15;
  u_near[0] += 2.0;
  const std::array<std::pair<State, Control>, 3> starts{
      std::pair{x_near, u15}, std::pair{x15, u_near}, std::pair{x_near, u_near}};
  for (const auto& [x, u] : starts) {
    auto integrator = std::make_unique<ocpgen::Integrator<M>>();
    ASSERT_EQ(call(*integrator, x, u).status, Status::success);
    const Result warm = call(*integrator, x15, u15);
    ASSERT_EQ(warm.status, Status::success);
    EXPECT_LT(max_difference(warm.x_next.data(), cold.x_next.data(), M::nx), same);
    // The sensitivities come from the LU at the final stages: as close as the stages are.
    double Sx_size = 0.0, Su_size = 0.0;
    for (const double v : cold.Sx) Sx_size = std::max(Sx_size, std::abs(v));
    for (const double v : cold.Su) Su_size = std::max(Su_size, std::abs(v));
    EXPECT_LT(max_difference(warm.Sx.data(), cold.Sx.data(), M::nx * M::nx), 1e-7 * Sx_size);
    EXPECT_LT(max_difference(warm.Su.data(), cold.Su.data(), M::nx * M::nu), 1e-7 * Su_size);
  }
}

// The result is the collocation solution: solving the step equations much more tightly (many
// calls, each starting where the last one ended) moves x_next by no more than the tolerance.
TEST(IntegratorHistory, OneColdCallSolvesTheCollocationEquations) {
  auto integrator = std::make_unique<ocpgen::Integrator<M>>();
  const Result cold = call(*integrator, x15, u15);
  ASSERT_EQ(cold.status, Status::success);
  Result settled;
  for (int k = 0; k < 20; ++k) settled = call(*integrator, x15, u15);
  ASSERT_EQ(settled.status, Status::success);
  EXPECT_LT(max_difference(settled.x_next.data(), cold.x_next.data(), M::nx), same);
  // and a settled call needs no more than the model's minimum of iterations per step
  EXPECT_EQ(integrator->newton_count(), M::integrator_steps * M::newton_iterations);
}

}  // namespace
