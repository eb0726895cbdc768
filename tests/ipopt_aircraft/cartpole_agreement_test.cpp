// The acceptance tests for correctness on the second model, the cart-pole of models/cartpole.ocp
// (generated at build time), so nothing is tuned to the aircraft alone: Ipopt's derivative
// checker accepts the NLP's derivatives, and the generated solver's full SQP converges to Ipopt's
// optimum when balancing near upright, swinging up with the force bound active, past the soft
// rail limit, and with an obstacle in the way of the pole tip.
#include <gtest/gtest.h>

#include <cartpole_solver.hpp>
#include <cmath>
#include <cstdio>
#include <memory>

#include <ocpgen_reference/shifted_solution.hpp>

#include "agreement.hpp"
#include "cartpole_cases.hpp"

namespace {

using Model = ::cartpole::Model;
using State = std::array<double, Model::nx>;
namespace ref = ocpgen::reference;
using cartpole_cases::parameters;
using cartpole_cases::straight_line_guess;
using agreement::Standing;

// Row numbers of h in models/cartpole.ocp's order.
constexpr int rail_right_row = 1, first_tip_row = 3;

ref::Parameters<Model> nominal() {
  return parameters([](::cartpole::Solver&) {});
}

struct Case {
  State x0;
  ref::Parameters<Model> p;
};

// Solves the case with Ipopt and SQP from the same guess and asserts the acceptance criteria;
// returns Ipopt's active set.
std::vector<agreement::Row> expect_sqp_reaches_ipopt(const Case& c, const char* label) {
  const ref::Guess<Model> guess = straight_line_guess(c.x0);
  const auto ipopt = ref::solve<Model>(c.x0, c.p, guess, agreement::ipopt_options());
  EXPECT_TRUE(ipopt.converged) << label << ": Ipopt " << ipopt.status_name;
  ocpgen::Status status{};
  const auto sqp = agreement::sqp_from<Model>(c.x0, c.p, guess, status);
  EXPECT_EQ(status, ocpgen::Status::success)
      << label << ": SQP status " << static_cast<int>(status) << " after " << sqp->sqp_stats().iterations
      << " iterations, KKT residual " << sqp->sqp_stats().kkt_residual;
  const auto a = agreement::trajectory_of(ipopt);
  const auto b = agreement::trajectory_of(*sqp);
  const agreement::Comparison d = agreement::compare<Model>(a, b, c.p);
  for (const agreement::Row& r : agreement::active_set(a, c.p)) {
    if (r.standing != Standing::inside)
      std::printf("  %s %d node %d %s\n", r.name.c_str(), r.index, r.node, agreement::name_of(r.standing));
  }
  std::printf("%s: Ipopt %d iterations %.3f s CPU, f = %.12g; SQP %d iterations; primal %.2e, objective %.2e, "
              "%d active rows, %zu differ\n",
              label, ipopt.iterations, ipopt.cpu_time, ipopt.objective, sqp->sqp_stats().iterations, d.primal,
              d.objective, d.active_rows, d.active_set_differences.size());
  EXPECT_NEAR(agreement::objective(a, c.p), ipopt.objective, 1e-8 * std::abs(ipopt.objective))
      << "the test's objective is not Ipopt's";
  EXPECT_LT(d.primal, 1e-6) << label;
  EXPECT_LT(d.objective, 1e-8) << label;
  for (const std::string& s : d.active_set_differences) ADD_FAILURE() << label << ": " << s;
  return agreement::active_set(a, c.p);
}

// Obstacles near the pole tip at the check points: the default ones, 100 m away, give obstacle
// rows near 1e6 whose forward differences lose ~1e-3 to rounding (not a derivative error).
TEST(CartpoleAgainstIpopt, DerivativeCheckerFindsNoErrors) {
  const auto p = parameters([](::cartpole::Solver& s) {
    s.set_tip_obstacle_all({0.2, 0.8, 0.6, -0.5});
    s.set_tip_active_all({1.0, 1.0});
  });
  const State hanging{0.0, 0.0, 0.0, 0.0, 0.0}, swinging{0.5, 1.5, 1.0, 4.0, 10.0};
  for (const State& x0 : {hanging, swinging}) {
    const ref::DerivativeCheck check = ref::check_derivatives<Model>(x0, p, straight_line_guess(x0));
    EXPECT_EQ(check.errors, 0) << check.log;
  }
}

TEST(CartpoleAgainstIpopt, BalanceNearUpright) {
  expect_sqp_reaches_ipopt({{0.3, M_PI - 0.2, 0.0, 0.0, 0.0}, nominal()}, "balance");
}

TEST(CartpoleAgainstIpopt, SwingUpWithTheForceBoundActive) {
  const auto weak = parameters([](::cartpole::Solver& s) { s.set_F_max_all(10.0); });  // N, 20 is never reached
  const auto rows = expect_sqp_reaches_ipopt({{0.0, 0.0, 0.0, 0.0, 0.0}, weak}, "swing-up");
  EXPECT_GT(agreement::count(rows, false, 4, Standing::at_lower) + agreement::count(rows, false, 4, Standing::at_upper),
            0)
      << "the force bound is never active";
}

TEST(CartpoleAgainstIpopt, PastTheSoftRailLimit) {
  const auto rows = expect_sqp_reaches_ipopt({{1.9, M_PI, 1.0, 0.0, 0.0}, nominal()}, "rail");
  EXPECT_GT(agreement::count(rows, true, rail_right_row, Standing::above), 0) << "no rail slack is positive";
}

// An L1-only soft row (the tip's obstacle, weight 100) active at the optimum: the obstacle low
// ahead of the tip's way, so that the tip must pass above it.
TEST(CartpoleAgainstIpopt, ObstacleInTheTipsWay) {
  const auto p = parameters([](::cartpole::Solver& s) {
    s.set_tip_obstacle_all({0.4, 0.8, 100.0, 100.0});
    s.set_tip_active_all({1.0, 0.0});
  });
  const auto rows = expect_sqp_reaches_ipopt({{0.3, M_PI - 0.2, 0.0, 0.0, 0.0}, p}, "obstacle");
  EXPECT_GT(agreement::count(rows, true, first_tip_row, Standing::at_lower) +
                agreement::count(rows, true, first_tip_row, Standing::below),
            0)
      << "the obstacle row is never active";
}

// With the obstacle just above the tip's way the NLP has (at least) two local minima, and from the
// straight-line guess the two solvers reach different ones (measured: Ipopt f = 13.787, SQP
// f = 15.689 after 24 iterations): each is a fixed point of the other solver, so both are KKT
// points of the same NLP and the difference is the problem's, not the SQP's.
TEST(CartpoleAgainstIpopt, ObstacleAboveTheTipsWayHasTwoLocalMinima) {
  const auto p = parameters([](::cartpole::Solver& s) {
    s.set_tip_obstacle_all({0.25, 0.9, 100.0, 100.0});
    s.set_tip_active_all({1.0, 0.0});
  });
  const State x0{0.3, M_PI - 0.2, 0.0, 0.0, 0.0};
  const ref::Guess<Model> guess = straight_line_guess(x0);
  ocpgen::Status status{};
  const auto sqp = agreement::sqp_from<Model>(x0, p, guess, status);
  ASSERT_EQ(status, ocpgen::Status::success) << "KKT residual " << sqp->sqp_stats().kkt_residual;
  const auto ipopt = ref::solve<Model>(x0, p, guess, agreement::ipopt_options());
  ASSERT_TRUE(ipopt.converged) << ipopt.status_name;
  const auto sqp_point = agreement::trajectory_of(*sqp);
  const auto ipopt_point = agreement::trajectory_of(ipopt);
  // Ipopt from the SQP's solution, and the SQP from Ipopt's, stay where they start.
  const auto ipopt_again = ref::solve<Model>(x0, p, ref::Guess<Model>{sqp_point.x, sqp_point.u}, agreement::ipopt_options());
  EXPECT_TRUE(ipopt_again.converged) << ipopt_again.status_name;
  const agreement::Comparison at_sqp = agreement::compare<Model>(agreement::trajectory_of(ipopt_again), sqp_point, p);
  EXPECT_LT(at_sqp.primal, 1e-6);
  EXPECT_LT(at_sqp.objective, 1e-8);
  EXPECT_TRUE(at_sqp.active_set_differences.empty());
  const auto sqp_again = agreement::sqp_from<Model>(x0, p, ref::Guess<Model>{ipopt_point.x, ipopt_point.u}, status);
  EXPECT_EQ(status, ocpgen::Status::success);
  const agreement::Comparison at_ipopt = agreement::compare<Model>(ipopt_point, agreement::trajectory_of(*sqp_again), p);
  EXPECT_LT(at_ipopt.primal, 1e-6);
  EXPECT_LT(at_ipopt.objective, 1e-8);
  EXPECT_TRUE(at_ipopt.active_set_differences.empty());
  std::printf("two minima: Ipopt f = %.10g, SQP f = %.10g (%d iterations); cross-started: %d Ipopt, %d SQP iterations\n",
              ipopt.objective, agreement::objective<Model>(sqp_point, p), sqp->sqp_stats().iterations,
              ipopt_again.iterations, sqp_again->sqp_stats().iterations);
}

// The NMPC warm start (reference/shifted_solution.hpp): node k takes node k+1's variables and
// multipliers, x_N is the old x_N flown by the repeated last control, the initial row's multiplier
// is the old first continuity multiplier negated; the next step's problem, from the old x_1,
// converges from it.
TEST(CartpoleAgainstIpopt, ShiftedSolutionIsTheNextStepsWarmStart) {
  const State x0{0.3, M_PI - 0.2, 0.0, 0.0, 0.0};
  const ref::Parameters<Model> p = nominal();
  const auto s = ref::solve<Model>(x0, p, straight_line_guess(x0), agreement::ipopt_options());
  ASSERT_TRUE(s.converged) << s.status_name;
  const ref::Solution<Model> shifted = ref::shifted_solution<Model>(s, p);
  for (int k = 0; k < Model::N; ++k) EXPECT_EQ(shifted.x[k], s.x[k + 1]) << k;
  for (int k = 0; k + 1 < Model::N; ++k) EXPECT_EQ(shifted.u[k], s.u[k + 1]) << k;
  EXPECT_EQ(shifted.u[Model::N - 1], s.u[Model::N - 1]);
  for (int i = 0; i < Model::nx; ++i) EXPECT_EQ(shifted.pi[0][i], -s.pi[1][i]) << i;
  ocpgen::Integrator<Model> integrator;
  std::array<double, Model::nx> flown{};
  ASSERT_EQ(integrator.integrate(s.x[Model::N].data(), s.u[Model::N - 1].data(), p[Model::N - 1].data(), flown.data(),
                                 nullptr, nullptr),
            ocpgen::Status::success);
  for (int i = 0; i < Model::nx; ++i) EXPECT_NEAR(shifted.x[Model::N][i], flown[i], 1e-12) << i;
  const auto warm = ref::solve<Model>(s.x[1], p, shifted, agreement::ipopt_options());
  const auto cold = ref::solve<Model>(s.x[1], p, straight_line_guess(s.x[1]), agreement::ipopt_options());
  EXPECT_TRUE(warm.converged) << warm.status_name;
  EXPECT_NEAR(warm.objective, cold.objective, 1e-8 * std::abs(cold.objective));
  std::printf("next step: warm from the shifted solution %d iterations, cold %d\n", warm.iterations, cold.iterations);
}

}  // namespace
