// Statuses of RiccatiIpm on bad input, and recovery: infeasible hard constraints, NaN in the data,
// the next good call; warm start from a solution saves iterations.
#include <gtest/gtest.h>

#include <limits>
#include <memory>

#include "ocp_qp_text.hpp"
#include "ocpgen/qp/riccati_ipm.hpp"

namespace ocpgen::qp::test {
namespace {

constexpr Dims kDims = aircraft_dims(20);

struct AircraftFixture : testing::Test {
  void SetUp() override { fill_aircraft_qp(read_ocpqp_text(aircraft_qp_path()), *qp); }
  bool solution_finite() const {
    bool ok = std::isfinite(sol->objective);
    for (int k = 0; k < kDims.N; ++k) ok = ok && sol->u[k].allFinite() && sol->x[k + 1].allFinite();
    return ok;
  }
  std::unique_ptr<OcpQp<kDims>> qp = std::make_unique<OcpQp<kDims>>();
  std::unique_ptr<OcpQpSolution<kDims>> sol = std::make_unique<OcpQpSolution<kDims>>();
  std::unique_ptr<RiccatiIpm<kDims>> solver = std::make_unique<RiccatiIpm<kDims>>();
};

TEST_F(AircraftFixture, CrossedHardBoundsAreInfeasibleAndNextCallSolves) {
  const double ub = qp->ubu[3](1);
  qp->ubu[3](1) = qp->lbu[3](1) - 1.0;
  EXPECT_EQ(solver->solve(*qp, *sol), Status::infeasible);
  EXPECT_TRUE(solution_finite());
  qp->ubu[3](1) = ub;
  EXPECT_EQ(solver->solve(*qp, *sol), Status::success);
}

// The thrust state u4 (x index 21) must reach 0.95 at stage 1 while the thrust reference is bounded
// and the thrust rate row limits how fast it may move: no feasible point exists.
TEST_F(AircraftFixture, UnreachableStateBoxIsInfeasible) {
  qp->lbx[1](3) = 0.95 - 0.19306;
  Status s = solver->solve(*qp, *sol);
  EXPECT_EQ(s, Status::infeasible);
  EXPECT_TRUE(solution_finite());
}

TEST_F(AircraftFixture, NanInAnyDataIsNonfiniteInputAndNextCallSolves) {
  ASSERT_EQ(solver->solve(*qp, *sol), Status::success);
  const double objective = sol->objective;
  double* fields[] = {&qp->A[4](2, 3), &qp->B[0](1, 1), &qp->b[7](0), &qp->Q[20](5, 5), &qp->q[3](2),
                      &qp->R[2](0, 0), &qp->S[1](0, 0), &qp->r[0](3), &qp->lbx[5](0), &qp->ubu[9](2),
                      &qp->C[6](3, 4), &qp->ug[2](1), &qp->CN(1, 1), &qp->Zl[4](0), &qp->zuN(2),
                      &qp->x0(9)};
  for (double* f : fields) {
    const double saved = *f;
    *f = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(solver->solve(*qp, *sol), Status::nonfinite_input);
    EXPECT_TRUE(solution_finite());
    *f = saved;
  }
  ASSERT_EQ(solver->solve(*qp, *sol), Status::success);
  EXPECT_NEAR(sol->objective, objective, 1e-9 * std::abs(objective));
}

// Finite data whose Newton steps overflow: numerical failure. The failed call must leave nothing
// behind (stale second-order terms, inf in the workspace): the next good QP is solved exactly as
// by a fresh solver.
TEST_F(AircraftFixture, OverflowIsNumericalFailureAndLeavesNoStateBehind) {
  auto fresh = std::make_unique<RiccatiIpm<kDims>>();
  auto fresh_sol = std::make_unique<OcpQpSolution<kDims>>();
  ASSERT_EQ(fresh->solve(*qp, *fresh_sol), Status::success);
  auto bad = std::make_unique<OcpQp<kDims>>(*qp);
  bad->b[2].setConstant(1e200);  // finite steps whose products dt .* dlam overflow
  EXPECT_EQ(solver->solve(*bad, *sol), Status::numerical_failure);
  EXPECT_TRUE(solution_finite());
  ASSERT_EQ(solver->solve(*qp, *sol), Status::success);
  EXPECT_EQ(solver->stats().iterations, fresh->stats().iterations);
  EXPECT_EQ(sol->objective, fresh_sol->objective);
  EXPECT_EQ(sol->u[0], fresh_sol->u[0]);
}

TEST_F(AircraftFixture, WarmStartFromSolutionSavesIterations) {
  ASSERT_EQ(solver->solve(*qp, *sol), Status::success);
  const int cold = solver->stats().iterations;
  solver->options().warm_start = true;
  ASSERT_EQ(solver->solve(*qp, *sol), Status::success);
  EXPECT_LT(solver->stats().iterations, cold);
  std::printf("cold start %d iterations, warm start %d\n", cold, solver->stats().iterations);
}

}  // namespace
}  // namespace ocpgen::qp::test
