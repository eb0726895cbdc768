// The exact Hessian of the Lagrangian on the cart-pole of models/cartpole.ocp (generated at build
// time with its second derivatives; RK4, 2 steps per interval): Ipopt's second-order derivative
// checker finds no errors, it equals the finite-difference Hessian, and Ipopt solves the OCP with it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cartpole_solver.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <ocpgen_reference/solve.hpp>

#include "cartpole_cases.hpp"
#include "hessian_agreement.hpp"

namespace {

using Model = ::cartpole::Model;
using State = std::array<double, Model::nx>;
namespace ref = ocpgen::reference;
using cartpole_cases::parameters;
using cartpole_cases::straight_line_guess;

static_assert(ocpgen::HasSecondDerivatives<Model>);

// The same model functions, integrator and interval on 8 intervals: Ipopt's second-order checker
// differences the Jacobian once per variable and compares it row by row with one Hessian per
// constraint, so its cost grows like N^3 (measured: minutes at the generated N = 40).
struct ShortCartpole : Model {
  static constexpr int N = 8;
};

template <class M>
ref::Parameters<M> first_nodes(const ref::Parameters<Model>& p) {
  return ref::Parameters<M>(p.begin(), p.begin() + M::N + 1);
}

// Both obstacles active and close to the pole tip's path, so the tip rows are curved.
ref::Parameters<Model> obstacles_near_the_tip() {
  return parameters([](::cartpole::Solver& s) {
    s.set_tip_obstacle_all({0.2, 0.8, 0.6, -0.5});
    s.set_tip_active_all({1.0, 1.0});
  });
}

ref::Options with(ref::Hessian hessian) {
  ref::Options o;
  o.hessian = hessian;
  return o;
}

constexpr State hanging{0.0, 0.0, 0.0, 0.0, 0.0}, swinging{0.5, 1.5, 1.0, 4.0, 10.0};

TEST(CartpoleExactHessian, SecondOrderCheckerFindsNoErrors) {
  using M = ShortCartpole;
  const auto p = first_nodes<M>(obstacles_near_the_tip());
  const State swung{0.05, 2.5, 0.5, 1.0, 2.0};  // within the terminal box: 0.4 s can reach it
  const auto optimum = ref::solve<M>(swung, p, straight_line_guess<M>(swung), with(ref::Hessian::exact));
  ASSERT_TRUE(optimum.converged) << optimum.status_name;
  const std::array<std::pair<const char*, ref::Guess<M>>, 3> points{{
      {"hanging", straight_line_guess<M>(hanging)},
      {"mid-swing", straight_line_guess<M>(swinging)},
      {"optimum of a short swing", ref::Guess<M>{optimum.x, optimum.u}},
  }};
  for (const auto& [label, at] : points) {
    const State x0 = at.x[0];
    const auto check =
        ref::check_derivatives<M>(x0, p, at, {.second_order = true, .hessian = ref::Hessian::exact});
    std::printf("%s: %d errors\n", label, check.errors);
    EXPECT_EQ(check.errors, 0) << label << "\n" << check.log;
    EXPECT_NE(check.log.find("for second derivatives"), std::string::npos) << check.log;
  }
}

TEST(CartpoleExactHessian, EqualsFiniteDifferences) {
  const auto p = obstacles_near_the_tip();
  const auto optimum = ref::solve<Model>(hanging, p, straight_line_guess(hanging), with(ref::Hessian::exact));
  ASSERT_TRUE(optimum.converged) << optimum.status_name;
  const double largest = hessian_agreement::largest_relative_difference<Model>(hanging, p, optimum, 0.5, 5.0, 0.5);
  std::printf("largest relative difference exact - finite differences: %.2e\n", largest);
  EXPECT_LT(largest, 1e-7);
}

// Swing-up, balancing near upright and the obstacle in the tip's way: the exact Hessian reaches the
// finite-difference Hessian's optimum along the same Newton iterates. (Against the limited-memory
// update, measured with cartpole_reference --hessian: docs/reference.md.)
TEST(CartpoleExactHessian, IpoptSolvesTheOcpWithIt) {
  const auto nominal = parameters([](::cartpole::Solver&) {});
  const auto obstacle = parameters([](::cartpole::Solver& s) {
    s.set_tip_obstacle_all({0.4, 0.8, 100.0, 100.0});
    s.set_tip_active_all({1.0, 0.0});
  });
  const State near_upright{0.3, M_PI - 0.2, 0.0, 0.0, 0.0};
  struct Case {
    const char* label;
    State x0;
    ref::Parameters<Model> p;
  };
  for (const Case& c : {Case{"swing-up", hanging, nominal}, Case{"balance", near_upright, nominal},
                        Case{"obstacle", near_upright, obstacle}}) {
    const auto guess = straight_line_guess(c.x0);
    const auto exact = ref::solve<Model>(c.x0, c.p, guess, with(ref::Hessian::exact));
    const auto fd = ref::solve<Model>(c.x0, c.p, guess, with(ref::Hessian::finite_difference));
    std::printf("%s: iterations / CPU s: exact %d / %.3f, finite differences %d / %.3f\n", c.label,
                exact.iterations, exact.cpu_time, fd.iterations, fd.cpu_time);
    ASSERT_TRUE(exact.converged) << c.label << ": " << exact.status_name;
    ASSERT_TRUE(fd.converged) << c.label << ": " << fd.status_name;
    EXPECT_NEAR(exact.objective, fd.objective, 1e-10 * std::abs(fd.objective)) << c.label;
    double largest = 0.0;
    for (int k = 0; k < Model::N; ++k)
      for (int i = 0; i < Model::nx; ++i)
        largest = std::max(largest, std::abs(exact.x[k + 1][i] - fd.x[k + 1][i]));
    EXPECT_LT(largest, 1e-7) << c.label;
    EXPECT_LE(std::abs(exact.iterations - fd.iterations), 2) << c.label;
  }
}

}  // namespace
