// Primal infeasibility certificate of RiccatiIpm: a double integrator that cannot reach its terminal
// position with a bounded control. No single row is crossed (lb <= ub everywhere); only the dynamics
// make the rows incompatible. The same row made soft is always satisfiable.
#include <gtest/gtest.h>

#include <limits>
#include <memory>

#include "ocpgen/qp/riccati_ipm.hpp"

namespace ocpgen::qp::test {
namespace {

// one state box (position) and one terminal general row (position), soft when enabled
constexpr Dims kDims{5, 2, 1, 1, 1, 0, 1, 0, 1};
constexpr double kInf = std::numeric_limits<double>::infinity();
// x0 = 0, |u| <= 1: the position after 5 steps is at most 0 + 1 + 2 + 3 + 4 = 10
constexpr double kReach = 10.0;

enum class Target { none, hard_box, soft_row };

std::unique_ptr<OcpQp<kDims>> double_integrator(Target target, double position) {
  auto qp = std::make_unique<OcpQp<kDims>>();
  for (int k = 0; k < kDims.N; ++k) {
    qp->A[k] << 1.0, 1.0, 0.0, 1.0;
    qp->B[k] << 0.0, 1.0;
    qp->b[k].setZero();
    qp->S[k].setZero();
    qp->R[k].setConstant(1.0);
    qp->r[k].setConstant(0.1);
    qp->idxbu[k].setZero();
    qp->lbu[k].setConstant(-1.0);
    qp->ubu[k].setConstant(1.0);
  }
  for (int k = 0; k <= kDims.N; ++k) {
    qp->Q[k].setIdentity();
    qp->q[k].setZero();
    qp->idxbx[k].setZero();
    qp->lbx[k].setConstant(-kInf);
    qp->ubx[k].setConstant(kInf);
  }
  qp->CN << 1.0, 0.0;
  qp->lgN.setConstant(-kInf);
  qp->ugN.setConstant(kInf);
  qp->idxsN.setZero();
  qp->ZlN.setConstant(10.0);
  qp->ZuN.setConstant(10.0);
  qp->zlN.setConstant(100.0);
  qp->zuN.setConstant(100.0);
  qp->x0.setZero();
  if (target == Target::hard_box) qp->lbx[kDims.N].setConstant(position);
  if (target == Target::soft_row) qp->lgN.setConstant(position);
  return qp;
}

bool finite(const OcpQpSolution<kDims>& sol) {
  bool ok = std::isfinite(sol.objective);
  for (int k = 0; k < kDims.N; ++k)
    ok = ok && sol.u[k].allFinite() && sol.x[k + 1].allFinite() && sol.pi[k].allFinite();
  return ok;
}

// The divergence test (multipliers above infeasibility_dual_bound) is switched off: the certificate
// alone must stop the solve; without it the solve runs to max_iterations.
TEST(Infeasibility, UnreachableHardStateBoxIsCertifiedEarly) {
  const auto qp = double_integrator(Target::hard_box, 2.0 * kReach);
  OcpQpSolution<kDims> sol;
  RiccatiIpm<kDims> solver;
  solver.options().infeasibility_dual_bound = kInf;
  EXPECT_EQ(solver.solve(*qp, sol), Status::infeasible);
  EXPECT_LT(solver.stats().iterations, solver.options().max_iterations);
  EXPECT_TRUE(finite(sol));
  double lam = 0.0;
  for (int k = 0; k <= kDims.N; ++k) lam = std::max(lam, sol.lam_lbx[k].cwiseAbs().maxCoeff());
  EXPECT_LT(lam, 1e10);
  EXPECT_GT(lam, 0.0);
}

TEST(Infeasibility, BarelyReachableHardStateBoxSolves) {
  const auto qp = double_integrator(Target::hard_box, 0.99 * kReach);
  OcpQpSolution<kDims> sol;
  RiccatiIpm<kDims> solver;
  ASSERT_EQ(solver.solve(*qp, sol), Status::success);
  EXPECT_GE(sol.x[kDims.N](0), 0.99 * kReach - 1e-6);
}

TEST(Infeasibility, SameRowSoftSolvesWithPositiveSlack) {
  const auto qp = double_integrator(Target::soft_row, 2.0 * kReach);
  OcpQpSolution<kDims> sol;
  RiccatiIpm<kDims> solver;
  ASSERT_EQ(solver.solve(*qp, sol), Status::success);
  EXPECT_GT(sol.slN(0), kReach - 1e-6);  // at least the unreachable part of the target
  EXPECT_NEAR(sol.x[kDims.N](0) + sol.slN(0), 2.0 * kReach, 1e-6);
}

TEST(Infeasibility, NextGoodCallSolvesAsAFreshSolver) {
  const auto bad = double_integrator(Target::hard_box, 2.0 * kReach);
  const auto good = double_integrator(Target::hard_box, 0.5 * kReach);
  OcpQpSolution<kDims> sol, fresh_sol;
  RiccatiIpm<kDims> solver, fresh;
  ASSERT_EQ(fresh.solve(*good, fresh_sol), Status::success);
  ASSERT_EQ(solver.solve(*bad, sol), Status::infeasible);
  ASSERT_EQ(solver.solve(*good, sol), Status::success);
  EXPECT_EQ(solver.stats().iterations, fresh.stats().iterations);
  EXPECT_EQ(sol.objective, fresh_sol.objective);
  for (int k = 0; k < kDims.N; ++k) EXPECT_EQ(sol.u[k], fresh_sol.u[k]);
}

}  // namespace
}  // namespace ocpgen::qp::test
