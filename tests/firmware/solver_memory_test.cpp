// The memory of the generated aircraft solver, part by part: prints the table of docs/firmware.md
// and checks that the parts account for the whole object and that the QP solver keeps no second
// copy of the QP's Hessian blocks or its constraint Jacobian.
#include <gtest/gtest.h>

#include <aircraft_solver.hpp>
#include <cstddef>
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

// The QP solver's own state, today about 203 KB (generic build): the Riccati cost matrices as
// packed triangles (a full padded P per stage would add about 33 KB), the inequality state
// without the terms that are formed again where read (they were 45 KB), no per-stage gradient.
TEST(SolverMemory, QpSolverKeepsOnlyWhatCrossesItsSweeps) {
  EXPECT_LT(sizeof(Ipm), 215'000u);
}

// A bound on the whole object: today's figure with little room, so that growth is a decision.
// (A 400 KB solver needs the QP data in the solver's own layout, symmetric Q storage and a float
// build: docs/firmware.md.)
TEST(SolverMemory, SolverStaysWithinItsBudget) { EXPECT_LE(sizeof(Solver), 600'000u); }

}  // namespace
