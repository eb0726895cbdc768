// The emitted Model of a small aircraft problem satisfies ocpgen::OcpModel and computes what the
// problem's expressions say.
#include <gtest/gtest.h>

#include <ocpgen/model.hpp>

#include "aircraft_test_model.hpp"
#include "expr/evaluator.hpp"
#include "test_functions.hpp"

namespace ocpgen::test {
namespace {

using M = aircraft_test::Model;
static_assert(ocpgen::OcpModel<M>);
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

}  // namespace
}  // namespace ocpgen::test
