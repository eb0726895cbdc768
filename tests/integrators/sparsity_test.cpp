// A model's structural sparsity pattern (M::ode_jacobian_x_col_start / _row, ..., and
// M::ode_jacobian_nonzeros, as generated models have) changes the collocation's work, not its
// results: the same ODE with and without the pattern integrates to the same x_next and [Sx Su] up
// to rounding, and the pattern reorders the LU's unknowns by degree.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>

#include "ocpgen/integrators/collocation_order.hpp"
#include "ocpgen/integrators/integrator.hpp"
#include "forward_from_jacobian.hpp"
#include "without_constraints.hpp"

namespace {

using ocpgen::IntegratorKind;
using ocpgen::Status;

// x0' = x1, x1' = -sin x0 + x1 x2 - x1 + u, x2' = -5 x2 + u^2: fx has the nonzeros (1,0), (0,1),
// (1,1), (1,2), (2,2); degrees (row + column) 2, 5, 3, so the pattern orders the states 0, 2, 1.
template <IntegratorKind kind, int stages>
struct Dense : ocpgen::testing::WithoutConstraints {
  static constexpr int nx = 3, nu = 1, np = 1, N = 4;
  static constexpr int ny = 1, nyN = 1, nh = 0, nhN = 0, nbx = 0, nbu = 0, nsh = 0, nshN = 0;
  static constexpr double dt = 0.4;
  static constexpr IntegratorKind integrator = kind;
  static constexpr int integrator_stages = stages;
  static constexpr int integrator_steps = 2;
  static constexpr int newton_iterations = 3;
  static constexpr std::array<int, nbx> idxbx{};
  static constexpr std::array<int, nbu> idxbu{};
  static constexpr std::array<int, nsh> idxsh{};
  static constexpr std::array<int, nshN> idxshN{};
  static constexpr std::array<double, np> default_parameters{5.0};

  static void ode(const double* x, const double* u, const double* p, double* f) noexcept {
    f[0] = x[1];
    f[1] = -std::sin(x[0]) + x[1] * x[2] - x[1] + u[0];
    f[2] = -p[0] * x[2] + u[0] * u[0];
  }
  static void ode_jacobian(const double* x, const double* u, const double* p, double* f, double* Jx,
                           double* Ju) noexcept {
    ode(x, u, p, f);
    for (int i = 0; i < nx * nx; ++i) Jx[i] = 0.0;
    Jx[1 + 0 * nx] = -std::cos(x[0]);
    Jx[0 + 1 * nx] = 1.0;
    Jx[1 + 1 * nx] = x[2] - 1.0;
    Jx[1 + 2 * nx] = x[1];
    Jx[2 + 2 * nx] = -p[0];
    Ju[0] = 0.0;
    Ju[1] = 1.0;
    Ju[2] = 2.0 * u[0];
  }
  static void ode_forward(const double* x, const double* u, const double* p, const double* S,
                          double* f, double* dS) noexcept {
    ocpgen::testing::forward_through_jacobian<Dense>(x, u, p, S, f, dS);
  }
  static void stage_residual(const double* x, const double*, const double*, double* r, double* Jx,
                             double* Ju) noexcept {
    r[0] = x[0];
    Jx[0] = 1.0;
    Jx[1] = Jx[2] = 0.0;
    Ju[0] = 0.0;
  }
  static void stage_weights(const double*, double* w) noexcept { w[0] = 1.0; }
  static void terminal_residual(const double* x, const double*, double* r, double* Jx) noexcept {
    r[0] = x[0];
    Jx[0] = 1.0;
    Jx[1] = Jx[2] = 0.0;
  }
  static void terminal_weights(const double*, double* w) noexcept { w[0] = 1.0; }
};

template <IntegratorKind kind, int stages>
struct WithPattern : Dense<kind, stages> {
  using Base = Dense<kind, stages>;
  static constexpr std::array<int, 4> ode_jacobian_x_col_start{0, 1, 3, 5};
  static constexpr std::array<int, 5> ode_jacobian_x_row{1, 0, 1, 1, 2};
  static constexpr std::array<int, 2> ode_jacobian_u_col_start{0, 2};
  static constexpr std::array<int, 2> ode_jacobian_u_row{1, 2};
  static void ode_jacobian_nonzeros(const double* x, const double* u, const double* p, double* f,
                                    double* jx, double* ju) noexcept {
    Base::ode(x, u, p, f);
    jx[0] = -std::cos(x[0]);
    jx[1] = 1.0;
    jx[2] = x[2] - 1.0;
    jx[3] = x[1];
    jx[4] = -p[0];
    ju[0] = 1.0;
    ju[1] = 2.0 * u[0];
  }
};

template <class M>
struct Result {
  std::array<double, M::nx> x_next{};
  std::array<double, M::nx * M::nx> Sx{};
  std::array<double, M::nx * M::nu> Su{};
};

// Two calls, the second warm-started, as in RTI.
template <class M>
Result<M> integrate_twice() {
  auto integrator = std::make_unique<ocpgen::Integrator<M>>();
  const std::array<double, 3> x{0.8, -0.5, 0.3};
  const std::array<double, 1> u{0.7};
  Result<M> r;
  for (int call = 0; call < 2; ++call) {
    EXPECT_EQ(integrator->integrate(x.data(), u.data(), M::default_parameters.data(), r.x_next.data(),
                                    r.Sx.data(), r.Su.data()),
              Status::success);
  }
  return r;
}

template <IntegratorKind kind, int stages>
void expect_same_with_and_without_pattern() {
  static_assert(ocpgen::HasOdeJacobianPattern<WithPattern<kind, stages>>);
  static_assert(!ocpgen::HasOdeJacobianPattern<Dense<kind, stages>>);
  const auto dense = integrate_twice<Dense<kind, stages>>();
  const auto sparse = integrate_twice<WithPattern<kind, stages>>();
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(sparse.x_next[i], dense.x_next[i], 1e-14) << i;
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(sparse.Sx[i], dense.Sx[i], 1e-13) << i;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(sparse.Su[i], dense.Su[i], 1e-13) << i;
  // Not trivially equal: x2 does not depend on x0 or x1, every other entry of Sx is nonzero.
  int nonzero = 0;
  for (int i = 0; i < 9; ++i) nonzero += dense.Sx[i] != 0.0;
  EXPECT_EQ(nonzero, 7);
}

TEST(CollocationSparsity, PatternOrdersTheUnknownsByDegree) {
  constexpr auto order = ocpgen::collocation_unknown_order<WithPattern<IntegratorKind::radau_iia, 2>, 2>();
  // (stage i, state r) at i * nx + r; states by degree 0, 2, 1, each state's stages together
  EXPECT_EQ(order, (std::array<int, 6>{0, 4, 2, 1, 5, 3}));
  constexpr auto natural = ocpgen::collocation_unknown_order<Dense<IntegratorKind::radau_iia, 2>, 2>();
  EXPECT_EQ(natural, (std::array<int, 6>{0, 2, 4, 1, 3, 5}));
}

TEST(CollocationSparsity, RadauWithAndWithoutPatternAgree) {
  expect_same_with_and_without_pattern<IntegratorKind::radau_iia, 2>();
  expect_same_with_and_without_pattern<IntegratorKind::radau_iia, 3>();
}

TEST(CollocationSparsity, GaussLegendreWithAndWithoutPatternAgree) {
  expect_same_with_and_without_pattern<IntegratorKind::gauss_legendre, 2>();
}

}  // namespace
