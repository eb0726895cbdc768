// RTI QPs of the aircraft (dumped from the closed loop: inactive obstacle rows with both bounds
// infinite, one-sided soft rows, gradients of size 1e2..1e4) solved from a cold start to the
// default tolerances and compared with Ipopt on the same QP; also the KKT conditions directly.
// The U-turn's, and the flip's first feedback QP, after the initial 3-iteration SQP: there a
// reduced Hessian H_uu loses a pivot to rounding near the solution (barrier weights ~1e14), which
// ended the solve with numerical_failure before the shifted Cholesky (small_cholesky.hpp).
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>

#include "full_space_qp.hpp"
#include "ipopt_qp.hpp"
#include "kkt_check.hpp"
#include "ocp_qp_text.hpp"
#include "ocpgen/qp/riccati_ipm.hpp"

namespace ocpgen::qp::test {
namespace {

constexpr Dims kAircraftRtiDims{20, 22, 4, 4, 4, 11, 0, 10, 0};

class AircraftRtiQp : public ::testing::TestWithParam<const char*> {};

TEST_P(AircraftRtiQp, SolvesToDefaultTolerancesAndMatchesIpopt) {
  using L = FullSpaceLayout<kAircraftRtiDims>;
  auto qp = std::make_unique<OcpQp<kAircraftRtiDims>>();
  auto sol = std::make_unique<OcpQpSolution<kAircraftRtiDims>>();
  auto solver = std::make_unique<RiccatiIpm<kAircraftRtiDims>>();
  const std::string path = std::string(OCPGEN_QP_DATA_DIR "/") + GetParam();
  fill_ocp_qp(read_ocpqp_text(path), *qp, [](int k) { return k; });

  ASSERT_EQ(solver->solve(*qp, *sol), Status::success);
  const IpmStats& st = solver->stats();
  EXPECT_LT(st.iterations, 40);
  const KktViolation v = kkt_violation(*qp, *sol);
  EXPECT_LE(v.stationarity, 1e-6);
  EXPECT_LE(v.primal, 1e-8);
  EXPECT_LE(v.complementarity, 1e-6);
  EXPECT_LE(v.sign, 0.0);

  const IpoptQpResult ref = solve_with_ipopt(to_full_space(*qp));
  ASSERT_TRUE(ref.solved);
  EXPECT_NEAR(sol->objective, ref.objective, 1e-8 * std::max(1.0, std::abs(ref.objective)));
  double primal = 0.0, scale = 1.0;
  for (int k = 0; k < kAircraftRtiDims.N; ++k) {
    primal = std::max(primal, (sol->u[k] - ref.z.segment(L::u(k), 4)).cwiseAbs().maxCoeff());
    primal = std::max(primal, (sol->x[k + 1] - ref.z.segment(L::x(k + 1), 22)).cwiseAbs().maxCoeff());
    scale = std::max({scale, sol->u[k].cwiseAbs().maxCoeff(), sol->x[k + 1].cwiseAbs().maxCoeff()});
  }
  EXPECT_LE(primal, 1e-6 * scale);
  std::printf("%s: %d iterations (%d shifted factorisations), objective %.10g (Ipopt %.10g), max "
              "primal difference %.1e (primal scale %.1e), KKT stat %.1e comp %.1e\n",
              GetParam(), st.iterations, st.shifted_factorisations, sol->objective, ref.objective, primal,
              scale, v.stationarity, v.complementarity);
}

INSTANTIATE_TEST_SUITE_P(Dumps, AircraftRtiQp,
                         ::testing::Values("uturn_rti_t00.5.txt", "uturn_rti_t01.5.txt",
                                           "uturn_rti_t02.5.txt", "flip_rti_t00.0.txt"));

}  // namespace
}  // namespace ocpgen::qp::test
