// A model without runtime parameters (tests/generated/models/no_parameters.ocp), generated at
// build time: its solver compiles warning-free and one real-time iteration moves the double
// integrator towards the origin within the control bound.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <no_parameters_solver.hpp>

namespace {

using Solver = no_parameters::Solver;

static_assert(no_parameters::Model::np == 0);
static_assert(no_parameters::Model::nx == 2 && no_parameters::Model::nu == 1);

TEST(NoParameters, OneRealTimeIterationSucceeds) {
  auto solver = std::make_unique<Solver>();
  const Solver::State x0{1.0, 0.0};
  solver->initialize(x0, solver->default_control());
  Solver::Control u{};
  EXPECT_EQ(solver->preparation(), ocpgen::Status::success);
  EXPECT_EQ(solver->feedback(x0, u), ocpgen::Status::success);
  EXPECT_TRUE(std::isfinite(u[0]));
  EXPECT_LT(u[0], 0.0) << "pushes back towards the origin";
  EXPECT_GE(u[0], -1.0 - 1e-9) << "within the bound";
  solver->shift();
}

}  // namespace
