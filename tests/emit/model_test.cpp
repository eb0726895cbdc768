// The emitted Model of a small aircraft problem satisfies ocpgen::OcpModel and computes what the
// problem's expressions say.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <type_traits>
#include <ocpgen/model.hpp>
#include <vector>

#include "aircraft_test_model.hpp"
#include "expr/evaluator.hpp"
#include "model_checks.hpp"
#include "test_functions.hpp"

namespace ocpgen::test {
namespace {

using M = aircraft_test::Model;
static_assert(ocpgen::OcpModel<M>);
static_assert(ocpgen::HasSecondDerivatives<M>);
static_assert(ocpgen::HasValueFunctions<M> && ocpgen::HasJacobianPatterns<M>);
static_assert(M::nx == 22 && M::nu == 4 && M::np == 4 && M::ny == 26 && M::nyN == 22);
static_assert(M::nh == 2 && M::nsh == 1 && M::idxsh[0] == 0 && M::nbx == 3 && M::nbu == 4);
static_assert(M::dt == 0.5 && M::integrator == ocpgen::IntegratorKind::radau_iia);

TEST(EmittedModel, OdeAndForwardSensitivitiesMatchTheEvaluator) {
  const ocp::Problem pr = aircraft_problem();
  std::vector<double> x = level_flight_state(50, 0.1, 4.6, 0.19);
  x[16] = 0.1;
  const std::vector<double> u = {1.0, -2.0, 0.5, 0.3};
  const std::array<double, M::np> p = M::default_parameters;
  std::vector<expr::Expr> in = pr.x;
  in.insert(in.end(), pr.u.begin(), pr.u.end());
  in.insert(in.end(), pr.p.begin(), pr.p.end());
  std::vector<double> at = x;
  at.insert(at.end(), u.begin(), u.end());
  at.insert(at.end(), p.begin(), p.end());
  const std::vector<double> f_ref = expr::evaluate(pr.ode, in, at);

  std::array<double, 22> f{}, f2{};
  std::array<double, 22 * 22> Jx{};
  std::array<double, 22 * 4> Ju{};
  M::ode(x.data(), u.data(), p.data(), f.data());
  M::ode_jacobian(x.data(), u.data(), p.data(), f2.data(), Jx.data(), Ju.data());
  for (int i = 0; i < 22; ++i) {
    EXPECT_NEAR(f[static_cast<std::size_t>(i)], f_ref[static_cast<std::size_t>(i)], 1e-12 * (1 + std::fabs(f_ref[static_cast<std::size_t>(i)])));
    EXPECT_EQ(f2[static_cast<std::size_t>(i)], f[static_cast<std::size_t>(i)]);
  }
  // With S = [I 0], dS = [fx, fu].
  std::array<double, 22 * 26> S{}, dS{};
  for (int i = 0; i < 22; ++i) S[static_cast<std::size_t>(i * 22 + i)] = 1.0;
  M::ode_forward(x.data(), u.data(), p.data(), S.data(), f2.data(), dS.data());
  for (int k = 0; k < 22 * 22; ++k) EXPECT_NEAR(dS[static_cast<std::size_t>(k)], Jx[static_cast<std::size_t>(k)], 1e-12 * (1 + std::fabs(Jx[static_cast<std::size_t>(k)])));
  for (int k = 0; k < 22 * 4; ++k) EXPECT_NEAR(dS[static_cast<std::size_t>(22 * 22 + k)], Ju[static_cast<std::size_t>(k)], 1e-12 * (1 + std::fabs(Ju[static_cast<std::size_t>(k)])));
  EXPECT_EQ(Ju[static_cast<std::size_t>(18 + 22 * 0)], 1.0);  // d u1' / d du1
}

TEST(EmittedModel, BoundsWeightsAndSlackWeightsComeFromTheParameters) {
  std::array<double, M::np> p = M::default_parameters;
  EXPECT_EQ(p[3], 63.0);
  p[3] = 40.0;
  std::array<double, M::nh> lh{}, uh{};
  M::stage_constraint_bounds(p.data(), lh.data(), uh.data());
  EXPECT_DOUBLE_EQ(uh[0], 0.95 * 40.0);
  EXPECT_EQ(lh[1], -0.75);
  std::array<double, M::nbu> lbu{}, ubu{};
  M::control_bounds(p.data(), lbu.data(), ubu.data());
  EXPECT_EQ(lbu[3], 0.0);
  EXPECT_EQ(ubu[0], 10.0);
  std::array<double, M::nsh> zl{}, zu{}, Zl{}, Zu{};
  M::stage_slack_weights(p.data(), zl.data(), zu.data(), Zl.data(), Zu.data());
  EXPECT_EQ(zu[0], 10.0);
  EXPECT_EQ(Zu[0], 100.0);
  std::array<double, M::ny> w{};
  M::stage_weights(p.data(), w.data());
  EXPECT_EQ(w[25], 0.5);
}

TEST(EmittedModel, ResidualJacobiansAreTheIdentityForStateAndControlResiduals) {
  const std::array<double, M::np> p = M::default_parameters;
  const std::vector<double> x = level_flight_state(50, 0.1, 4.6, 0.19);
  const std::array<double, 4> u = {0.1, 0.2, 0.3, 0.4};
  std::array<double, M::ny> r{};
  std::array<double, M::ny * M::nx> Jx{};
  std::array<double, M::ny * M::nu> Ju{};
  M::stage_residual(x.data(), u.data(), p.data(), r.data(), Jx.data(), Ju.data());
  EXPECT_EQ(r[24], 0.3);  // r = [x; u]
  for (int i = 0; i < 22; ++i) EXPECT_EQ(Jx[static_cast<std::size_t>(i * M::ny + i)], 1.0);
  EXPECT_EQ(Ju[static_cast<std::size_t>(3 * M::ny + 25)], 1.0);
  std::array<double, M::nh> h{};
  std::array<double, M::nh * M::nx> Hx{};
  std::array<double, M::nh * M::nu> Hu{};
  M::stage_constraint(x.data(), u.data(), p.data(), h.data(), Hx.data(), Hu.data());
  EXPECT_NEAR(h[0], 50.0, 1e-12);
  EXPECT_NEAR(Hx[static_cast<std::size_t>(3 * M::nh)], 1.0, 1e-12);  // d|v|/dv_x at v = (50, 0, 0)
}

TEST(EmittedModel, ValueFunctionsAndJacobianPatternsAgreeWithTheFullFunctions) {
  expect_valid_patterns<M>();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-0.3, 0.3);
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<double> x = level_flight_state(50, 0.1, 4.6, 0.19);
    std::array<double, M::nu> u{};
    std::array<double, M::np> p = M::default_parameters;
    for (double& v : x) v += d(rng);
    for (double& v : u) v = d(rng);
    for (double& v : p) v += d(rng);
    expect_value_functions_match<M>(x.data(), u.data(), p.data());
    EXPECT_GT(expect_jacobians_inside_patterns<M>(x.data(), u.data(), p.data()), 0);
  }
}

TEST(EmittedModel, NodeDataAndSoftRowIndicesNameTheParametersAndSlacks) {
  using aircraft_test::NodeData;
  static_assert(NodeData::wind_offset == 0 && NodeData::wind_size == 3 && NodeData::v_max_offset == 3);
  static_assert(std::is_same_v<decltype(NodeData::v_max), double>);
  static_assert(aircraft_test::SoftRowIndex::airspeed == 0);
  const NodeData d = NodeData::from_parameters(M::default_parameters);
  EXPECT_EQ(d.v_max, 63.0);
  std::array<double, M::np> back{};
  d.to_parameters(back);
  EXPECT_EQ(back, M::default_parameters);
}

// The emitted weighted Hessian H = d2(c'g)/dz2 against central differences of the emitted
// gradient J(z)' c: equal to the differences' O(h^2) error, and symmetric.
using Gradient = std::function<std::vector<double>(const std::vector<double>& z)>;
void expect_hessian_is_the_gradients_derivative(const std::vector<double>& H, const Gradient& gradient,
                                                const std::vector<double>& z, const char* what) {
  const std::size_t n = z.size();
  ASSERT_EQ(H.size(), n * n);
  double largest = 0.0;
  for (double v : H) largest = std::max(largest, std::fabs(v));
  EXPECT_GT(largest, 0.0) << what << ": no curvature at all";
  for (std::size_t j = 0; j < n; ++j) {
    const double h = 1e-5 * std::max(1.0, std::fabs(z[j]));
    std::vector<double> plus = z, minus = z;
    plus[j] += h;
    minus[j] -= h;
    const std::vector<double> gp = gradient(plus), gm = gradient(minus);
    for (std::size_t i = 0; i < n; ++i) {
      const double fd = (gp[i] - gm[i]) / (2 * h), exact = H[i + n * j];
      EXPECT_NEAR(exact, fd, 1e-6 * std::max(1.0, largest)) << what << " (" << i << ", " << j << ")";
      EXPECT_EQ(exact, H[j + n * i]) << what << " symmetric at (" << i << ", " << j << ")";
    }
  }
}

// J' c for a column-major m x n Jacobian.
std::vector<double> transposed_times(const std::vector<double>& J, const std::vector<double>& c, std::size_t n) {
  std::vector<double> g(n, 0.0);
  for (std::size_t col = 0; col < n; ++col)
    for (std::size_t r = 0; r < c.size(); ++r) g[col] += J[r + c.size() * col] * c[r];
  return g;
}

// A stage function's z = [x; u] Jacobian [Jx Ju] from its (x, u) outputs.
template <int m, class Fn>
std::vector<double> stage_gradient(const std::vector<double>& z, const std::vector<double>& c, const double* p, Fn fn) {
  std::array<double, (m > 0 ? m : 1)> value{};
  std::vector<double> J(static_cast<std::size_t>(m * (M::nx + M::nu)));
  fn(z.data(), z.data() + M::nx, p, value.data(), J.data(), J.data() + m * M::nx);
  return transposed_times(J, c, static_cast<std::size_t>(M::nx + M::nu));
}

TEST(EmittedModel, SecondDerivativesAreTheDerivativesOfTheWeightedGradients) {
  std::array<double, M::np> p = M::default_parameters;
  std::vector<double> z = level_flight_state(50, 0.1, 4.6, 0.19);
  z[16] = 0.1;
  for (double v : {1.0, -2.0, 0.5, 0.3}) z.push_back(v);
  const std::size_t nz = z.size();
  std::vector<double> H(nz * nz);

  std::vector<double> lam(M::nx);
  for (int i = 0; i < M::nx; ++i) lam[static_cast<std::size_t>(i)] = 0.1 * (i % 5) - 0.2;
  M::ode_hessian(z.data(), z.data() + M::nx, p.data(), lam.data(), H.data());
  expect_hessian_is_the_gradients_derivative(H, [&](const std::vector<double>& at) {
    return stage_gradient<M::nx>(at, lam, p.data(), [](const double* x, const double* u, const double* pp, double* f, double* Jx, double* Ju) {
      M::ode_jacobian(x, u, pp, f, Jx, Ju);
    });
  }, z, "ode_hessian");

  const std::vector<double> mu = {0.7, -1.3};
  M::stage_constraint_hessian(z.data(), z.data() + M::nx, p.data(), mu.data(), H.data());
  expect_hessian_is_the_gradients_derivative(H, [&](const std::vector<double>& at) {
    return stage_gradient<M::nh>(at, mu, p.data(), M::stage_constraint);
  }, z, "stage_constraint_hessian");

  // This problem's residuals are [x; u] and x: linear, so their Hessians are zero.
  std::vector<double> c(M::ny, 1.0), cN(M::nyN, 1.0);
  std::vector<double> HN(static_cast<std::size_t>(M::nx * M::nx), 1.0);
  M::stage_residual_hessian(z.data(), z.data() + M::nx, p.data(), c.data(), H.data());
  for (double v : H) EXPECT_EQ(v, 0.0);
  M::terminal_residual_hessian(z.data(), p.data(), cN.data(), HN.data());
  for (double v : HN) EXPECT_EQ(v, 0.0);
}

}  // namespace
}  // namespace ocpgen::test
