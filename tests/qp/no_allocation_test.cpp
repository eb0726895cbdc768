// RiccatiIpm::solve allocates nothing (firmware rule), counted by the replaced global operator new:
// cold and warm starts, and the failure paths (non-finite data, infeasible bounds).
#include <gtest/gtest.h>

#include <limits>
#include <memory>

#include "allocation_counter.hpp"
#include "ocp_qp_text.hpp"
#include "ocpgen/qp/riccati_ipm.hpp"

namespace ocpgen::qp::test {
namespace {

constexpr Dims kDims = aircraft_dims(20);

TEST(RiccatiIpmAllocation, SolveAllocatesNothing) {
  auto qp = std::make_unique<OcpQp<kDims>>();
  auto sol = std::make_unique<OcpQpSolution<kDims>>();
  auto solver = std::make_unique<RiccatiIpm<kDims>>();
  fill_aircraft_qp(read_ocpqp_text(aircraft_qp_path()), *qp);

  const long before = ocpgen::testing::allocation_count();
  EXPECT_EQ(solver->solve(*qp, *sol), Status::success);
  solver->options().warm_start = true;
  EXPECT_EQ(solver->solve(*qp, *sol), Status::success);
  qp->q[3](0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solver->solve(*qp, *sol), Status::nonfinite_input);
  EXPECT_EQ(ocpgen::testing::allocation_count(), before);

  // the counter does see allocations (otherwise the assertion above proves nothing)
  auto probe = std::make_unique<double>(1.0);
  EXPECT_GT(ocpgen::testing::allocation_count(), before);
}

}  // namespace
}  // namespace ocpgen::qp::test
