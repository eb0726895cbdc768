// The memory of the generated aircraft solver, part by part: prints the table of docs/firmware.md
// and checks that the parts account for the whole object and that the QP solver keeps no second
// copy of the QP's Hessian blocks or its constraint Jacobian.
#include <gtest/gtest.h>

#include <aircraft_solver.hpp>
#include <cstddef>
#include <cstdint>
#include <cstdio>

namespace {

using Solver = ::aircraft::Solver;
using M = ::aircraft::Model;
using Ipm = ocpgen::qp::RiccatiIpm<Solver::dims>;
using Integrator = ocpgen::Integrator<M>;

struct Part {
  const char* name;
  std::size_t bytes;
};

constexpr std::size_t kIterateBytes =
    sizeof(double) * ((M::N + 1) * M::np                  // parameters
                      + (M::N + 1) * M::nx + M::N * M::nu      // iterate
                      + M::N * M::nh + M::nhN);          // path-constraint values

// The NLP layer's workspace: one node's residual Jacobian or the SQP's line-search trial point.
constexpr std::size_t kResidualJacobianBytes =
    sizeof(double) * (M::ny * (M::nx + M::nu) > M::nyN * M::nx ? M::ny * (M::nx + M::nu)
                                                                : M::nyN * M::nx);
constexpr std::size_t kTrialBytes = sizeof(double) * ((M::N + 1) * M::nx + M::N * M::nu);
constexpr std::size_t kWorkspaceBytes = kResidualJacobianBytes > kTrialBytes ? kResidualJacobianBytes : kTrialBytes;

constexpr Part kParts[] = {
    {"QP data (ocpgen::qp::OcpQp)", sizeof(Solver::Qp)},
    {"QP solver workspace (qp::RiccatiIpm)", sizeof(Ipm)},
    {"QP solution and accepted multipliers (2 x qp::OcpQpSolution)", 2 * sizeof(Solver::QpSolution)},
    {"integrator workspace (one, shared by the intervals)", sizeof(Integrator)},
    {"integrator warm starts (one per interval)", M::N * sizeof(Integrator::WarmStart)},
    {"parameters, iterate, constraint values", kIterateBytes},
    {"workspace: a node's residual Jacobian or the line-search trial point", kWorkspaceBytes},
    {"advanced-step predictor (applied and predicted state, first-stage gain)", sizeof(ocpgen::AdvancedStep<M>)},
};

std::size_t parts_total() {
  std::size_t total = 0;
  for (const Part& p : kParts) total += p.bytes;
  return total;
}

TEST(SolverMemory, PartsAccountForTheWholeSolver) {
  std::printf("| part | bytes |\n|---|---:|\n");
  for (const Part& p : kParts) std::printf("| %s | %zu |\n", p.name, p.bytes);
  const std::size_t rest = sizeof(Solver) - parts_total();
  std::printf("| options, statistics, flags, alignment | %zu |\n", rest);
  std::printf("| **sizeof(aircraft::Solver)** | **%zu** |\n", sizeof(Solver));
  EXPECT_LE(parts_total(), sizeof(Solver));
  EXPECT_LT(rest, 1024u);
}

// The QP solver's per-stage copies: only [B A; D C]' (padded), and per stage the Riccati factors
// and the inequality state. A copy of the Hessian blocks or a second copy of the Jacobian (as it
// once held: 733 KB) would add 133 or 166 KB for the aircraft.
TEST(SolverMemory, QpSolverHoldsOneCopyOfTheStageJacobianAndNoneOfTheHessian) {
  constexpr int nz = M::nx + M::nu;
  constexpr std::size_t hessian_blocks = M::N * sizeof(double) * nz * nz;
  EXPECT_LT(sizeof(Ipm), 460'000u);
  EXPECT_LT(sizeof(Ipm), sizeof(Solver::Qp) + 2 * hessian_blocks);
}

// Q_k is symmetric and stored once, as its lower triangle: 253 numbers per block for the aircraft
// instead of 484 (the full blocks took 81 KB, the packed ones 42 KB).
TEST(SolverMemory, QpDataHoldsTheSymmetricCostBlocksOnce) {
  constexpr std::size_t triangle = M::nx * (M::nx + 1) / 2;
  EXPECT_LE(sizeof(Solver::Qp::Q), (M::N + 1) * sizeof(double) * (triangle + 1));
  EXPECT_LT(sizeof(Solver::Qp), 220'000u);
}

// The QP solver's own state, today about 162 KB (generic build): the Riccati cost matrices as
// packed triangles (a full padded P per stage would add about 33 KB), the inequality state
// without the terms that are formed again where read (they were 67 KB: the soft rows' lam / t,
// the complementarity residuals and the reciprocals; then 19 KB: the bounds, the masks as
// Scalars and the soft rows' stationarity residuals), no per-stage gradient.
TEST(SolverMemory, QpSolverKeepsOnlyWhatCrossesItsSweeps) {
  EXPECT_LT(sizeof(Ipm), 165'000u);
}

// One stage's inequality state holds the masks (one bit a row and side) and the soft rows'
// indices, the iterate (4 stacked-row and 4 soft-row vectors), its primal residuals (2), w and
// gamma (2) and the step (4 + 4). Formed again where read (stage_inequalities.hpp): the bounds
// (read in the QP), the masks' 0 / 1 factors, the soft rows' stationarity residuals, the
// complementarity residuals and reciprocals; each stored would add at least one soft-row vector.
TEST(SolverMemory, InequalityStateHoldsNoTermFormedAgain) {
  using Ineq = ocpgen::qp::StageInequalities<Ipm::nc, Solver::dims.ns>;
  constexpr std::size_t row = sizeof(double) * Ipm::nc, soft = sizeof(double) * Solver::dims.ns;
  constexpr std::size_t indices = sizeof(int) * Solver::dims.ns;
  constexpr std::size_t masks = 2 * sizeof(std::uint32_t) * ((Ipm::nc + 31) / 32);
  EXPECT_LE(sizeof(Ineq), 12 * row + 8 * soft + indices + masks + 16);
  EXPECT_LT(sizeof(Ineq), 12 * row + 9 * soft);
}

// The masks are bits and reproduce the factors they replace: 1 where the side is present.
TEST(SolverMemory, RowMaskFactorsAreTheBits) {
  ocpgen::qp::RowMask<37> mask;
  for (int i = 0; i < 37; ++i) mask.set(i, i % 3 == 0 || i == 36);
  mask.set(3, false);
  const Eigen::Matrix<double, 37, 1> f = mask.factors<double>();
  for (int i = 0; i < 37; ++i) {
    const bool on = (i % 3 == 0 && i != 3) || i == 36;
    EXPECT_EQ(mask(i), on) << i;
    EXPECT_EQ(f(i), on ? 1.0 : 0.0) << i;
  }
}

// A bound on the whole object: today's figure (511,584 B, generic build) with little room, so
// that growth is a decision. (What a 400 KB solver still needs: docs/firmware.md.)
TEST(SolverMemory, SolverStaysWithinItsBudget) { EXPECT_LE(sizeof(Solver), 516'000u); }

}  // namespace
