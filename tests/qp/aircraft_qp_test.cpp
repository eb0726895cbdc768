// The aircraft QP of tests/qp/data solved from a cold start and compared with HPIPM's solution.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "ocp_qp_text.hpp"
#include "ocpgen/qp/riccati_ipm.hpp"

namespace ocpgen::qp::test {
namespace {

constexpr Dims kDims = aircraft_dims(20);

// "x3", "u0", ... as in the solution file
std::string stage_name(char prefix, int k) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%c%d", prefix, k);
  return buf;
}

TEST(AircraftQp, MatchesHpipmSolution) {
  const OcpQpText text = read_ocpqp_text(aircraft_qp_path());
  const OcpQpText reference = read_ocpqp_text(aircraft_solution_path());
  auto qp = std::make_unique<OcpQp<kDims>>();
  auto sol = std::make_unique<OcpQpSolution<kDims>>();
  auto solver = std::make_unique<RiccatiIpm<kDims>>();
  fill_aircraft_qp(text, *qp);

  ASSERT_EQ(solver->solve(*qp, *sol), Status::success);
  const IpmStats& st = solver->stats();
  EXPECT_LE(st.res_stat, 1e-8);
  EXPECT_LE(st.res_eq, 1e-8);
  EXPECT_LE(st.res_comp, 1e-8);

  const double obj_ref = entry(reference.global, "obj")(0);
  EXPECT_NEAR(sol->objective, obj_ref, 1e-6 * std::abs(obj_ref));
  double max_dx = 0.0, max_du = 0.0;
  for (int k = 0; k <= kDims.N; ++k) {
    Vec<kDims.nx> x_ref;
    copy_entry(reference.global, stage_name('x', k), x_ref);
    max_dx = std::max(max_dx, (sol->x[k] - x_ref).cwiseAbs().maxCoeff());
    if (k == kDims.N) continue;
    Vec<kDims.nu> u_ref;
    copy_entry(reference.global, stage_name('u', k), u_ref);
    max_du = std::max(max_du, (sol->u[k] - u_ref).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(max_dx, 1e-6);
  EXPECT_LE(max_du, 1e-6);
  std::printf("aircraft QP: objective %.10f (HPIPM %.10f), %d iterations, max |dx| %.1e, max |du| %.1e\n"
              "  u0 = [%.8f, %.8f, %.8f, %.8f]\n",
              sol->objective, obj_ref, st.iterations, max_dx, max_du, sol->u[0](0), sol->u[0](1),
              sol->u[0](2), sol->u[0](3));
}

}  // namespace
}  // namespace ocpgen::qp::test
