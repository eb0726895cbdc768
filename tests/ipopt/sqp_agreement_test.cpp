// The reference and the RTI solver's full SQP solve the same NLP: on the LQ model SQP lands on
// Ipopt's optimum from a cold start, and on the pendulum (RK4 and Radau) Ipopt's optimum is a fixed
// point of SQP: started there, SQP converges without moving away. Convention mismatches (which
// nodes carry h and bounds, slack signs, the collocation map) would show as a step or a KKT error.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <ocpgen/rti.hpp>
#include <ocpgen_reference/solve.hpp>

#include "models/double_integrator.hpp"
#include "models/pendulum.hpp"

namespace {

using ocpgen::IntegratorKind;
namespace ref = ocpgen::reference;

template <class M>
double largest_difference(const ref::Solution<M>& ipopt, const ocpgen::RtiSolver<M>& rti) {
  double d = 0.0;
  for (int k = 0; k <= M::N; ++k)
    for (int i = 0; i < M::nx; ++i) d = std::max(d, std::abs(ipopt.x[k][i] - rti.state(k)[i]));
  for (int k = 0; k < M::N; ++k)
    for (int i = 0; i < M::nu; ++i) d = std::max(d, std::abs(ipopt.u[k][i] - rti.control(k)[i]));
  return d;
}

TEST(SqpAgreement, LinearQuadraticSqpReachesTheIpoptOptimum) {
  using M = ipopt_test_models::DoubleIntegrator<IntegratorKind::explicit_rk4>;
  const std::array<double, 2> x0{1.0, -0.5};
  const auto ipopt = ref::solve<M>(x0, ref::default_parameters<M>());
  ASSERT_TRUE(ipopt.converged) << ipopt.status_name;
  auto rti = std::make_unique<ocpgen::RtiWithSqp<M>>();
  ASSERT_EQ(rti->sqp(x0), ocpgen::Status::success);
  EXPECT_LT(largest_difference(ipopt, *rti), 1e-7);
}

template <class M>
void expect_ipopt_optimum_is_an_sqp_fixed_point() {
  const std::array<double, 2> x0{0.1, 0.0};
  const auto ipopt = ref::solve<M>(x0, ref::default_parameters<M>());
  ASSERT_TRUE(ipopt.converged) << ipopt.status_name;
  auto rti = std::make_unique<ocpgen::RtiWithSqp<M>>();
  for (int k = 0; k <= M::N; ++k) rti->set_state_guess(k, ipopt.x[k]);
  for (int k = 0; k < M::N; ++k) rti->set_control_guess(k, ipopt.u[k]);
  ASSERT_EQ(rti->sqp(x0), ocpgen::Status::success) << "KKT residual " << rti->sqp_stats().kkt_residual;
  EXPECT_LE(rti->sqp_stats().iterations, 3);
  EXPECT_LT(largest_difference(ipopt, *rti), 1e-8);
}

TEST(SqpAgreement, PendulumOptimumIsAnSqpFixedPointWithRk4) {
  expect_ipopt_optimum_is_an_sqp_fixed_point<ipopt_test_models::Pendulum<IntegratorKind::explicit_rk4>>();
}

TEST(SqpAgreement, PendulumOptimumIsAnSqpFixedPointWithRadau) {
  expect_ipopt_optimum_is_an_sqp_fixed_point<ipopt_test_models::Pendulum<IntegratorKind::radau_iia>>();
}

}  // namespace
