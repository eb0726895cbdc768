// No allocation: this executable links the counting global operator new (tests/support)
// and asserts that preparation, feedback, shift and sqp allocate nothing, for every integrator.
// It also reports the solver object's size (all of its memory).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <memory>

#include "allocation_counter.hpp"
#include "ocpgen/rti.hpp"
#include "oscillator.hpp"
#include "pendulum.hpp"

namespace {

using ocpgen::IntegratorKind;
using ocpgen::Status;

template <class M>
void expect_no_allocation(const char* name) {
  auto solver = std::make_unique<ocpgen::RtiSolver<M>>();  // the one allocation, before counting
  std::printf("sizeof(RtiSolver<%s>) = %zu bytes\n", name, sizeof(ocpgen::RtiSolver<M>));
  std::array<double, M::nx> x{};
  x[0] = 0.3;
  std::array<double, M::nu> u{};
  const long before = ocpgen::testing::allocation_count();
  for (int step = 0; step < 5; ++step) {
    EXPECT_EQ(solver->preparation(), Status::success);
    EXPECT_EQ(solver->feedback(x, u), Status::success);
    solver->shift();
  }
  std::array<double, M::nx> bad = x;
  bad[0] = NAN;
  EXPECT_EQ(solver->feedback(bad, u), Status::nonfinite_input);  // the failure path as well
  EXPECT_NE(solver->sqp(x), Status::nonfinite_input);
  EXPECT_EQ(ocpgen::testing::allocation_count() - before, 0) << name;
}

TEST(RtiAllocation, NoAllocationWithErk4) {
  const long before = ocpgen::testing::allocation_count();
  auto probe = std::make_unique<int>(1);  // the counter is live
  EXPECT_EQ(ocpgen::testing::allocation_count() - before, 1);
  expect_no_allocation<test_models::Pendulum<IntegratorKind::explicit_rk4, 4, 2>>("pendulum, RK4");
  expect_no_allocation<test_models::Oscillator<IntegratorKind::explicit_rk4, 4, 2>>(
      "oscillator, RK4");
}

TEST(RtiAllocation, NoAllocationWithCollocation) {
  expect_no_allocation<test_models::Pendulum<IntegratorKind::radau_iia, 2, 2, 2>>(
      "pendulum, Radau IIA s=2");
  expect_no_allocation<test_models::Pendulum<IntegratorKind::gauss_legendre, 3, 1, 3>>(
      "pendulum, Gauss-Legendre s=3");
}

}  // namespace
