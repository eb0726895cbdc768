// Iterative refinement of the QP solver's Newton step (qp/detail/ipm_refinement.hpp) on the
// aircraft QPs of tests/qp/data.
//  - The flip's first RTI QP (flip_rti_t00.0.txt) stalls in float without refinement: its
//    stationarity residual stays above tol_stat and the solver stops at its iteration cap. With
//    the float defaults (one pass, residual in double) it converges, to the double solution.
// Every configuration's outcome is printed (docs/precision.md quotes them).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include "ocp_qp_text.hpp"
#include "ocpgen/qp/riccati_ipm.hpp"

namespace ocpgen::qp::test {
namespace {

constexpr Dims kRtiDouble{20, 22, 4, 4, 4, 11, 0, 10, 0};
constexpr Dims kRtiFloat{20, 22, 4, 4, 4, 11, 0, 10, 0, Precision::float_};

template <Dims dm>
struct Solved {
  std::unique_ptr<OcpQpSolution<dm>> sol = std::make_unique<OcpQpSolution<dm>>();
  Status status = Status::numerical_failure;
  IpmStats stats;
};

// The dump `name` solved at the defaults of its precision, with `refinement_steps` passes.
template <Dims dm>
Solved<dm> solve(const std::string& name, int refinement_steps, bool wide = true) {
  auto qp = std::make_unique<OcpQp<dm>>();
  fill_ocp_qp(read_ocpqp_text(std::string(OCPGEN_QP_DATA_DIR "/") + name), *qp, [](int k) { return k; });
  auto ipm = std::make_unique<RiccatiIpm<dm>>();
  ipm->options().refinement_steps = refinement_steps;
  ipm->options().refinement_wide = wide;
  Solved<dm> s;
  s.status = ipm->solve(*qp, *s.sol);
  s.stats = ipm->stats();
  std::printf("%s %s, refinement %d%s: %s, %d iterations, stationarity %.2e (relative)\n", name.c_str(),
              dm.precision == Precision::float_ ? "float" : "double", refinement_steps,
              wide ? " wide" : "", to_string(s.status), s.stats.iterations, s.stats.res_stat / s.stats.stat_scale);
  return s;
}

template <Dims da, Dims db>
double largest_control_difference(const OcpQpSolution<da>& a, const OcpQpSolution<db>& b) {
  double d = 0.0;
  for (int k = 0; k < da.N; ++k)
    d = std::max(d, (a.u[k].template cast<double>() - b.u[k].template cast<double>()).cwiseAbs().maxCoeff());
  return d;
}

TEST(FloatRefinement, FlipQpThatStallsWithoutRefinementConvergesWithIt) {
  const auto plain = solve<kRtiFloat>("flip_rti_t00.0.txt", 0);
  EXPECT_EQ(plain.status, Status::max_iterations);
  EXPECT_GT(plain.stats.res_stat, IpmOptions::defaults<float>().tol_stat * plain.stats.stat_scale);
  const auto narrow = solve<kRtiFloat>("flip_rti_t00.0.txt", 1, false);
  const auto refined = solve<kRtiFloat>("flip_rti_t00.0.txt", IpmOptions::defaults<float>().refinement_steps);
  ASSERT_EQ(refined.status, Status::success);
  const auto reference = solve<kRtiDouble>("flip_rti_t00.0.txt", 0);
  ASSERT_EQ(reference.status, Status::success);
  const double d = largest_control_difference(*refined.sol, *reference.sol);
  std::printf("largest |u_float - u_double| %.2e (narrow refinement: %s)\n", d, to_string(narrow.status));
  // measured 3.1e-3 on controls of up to 10 (surface rate commands)
  EXPECT_LE(d, 2e-2);
}

}  // namespace
}  // namespace ocpgen::qp::test
