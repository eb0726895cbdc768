// The QP solver's float instantiation (Dims::precision = Precision::float_) on the aircraft QPs of
// tests/qp/data, against the double solver on the same QPs: both succeed, and the float solution
// agrees with the double one to the float solver's tolerances (qp::IpmOptions::defaults<float>;
// docs/precision.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "ocp_qp_text.hpp"
#include "ocpgen/qp/riccati_ipm.hpp"

namespace ocpgen::qp::test {
namespace {

constexpr Dims single(Dims d) {
  d.precision = Precision::float_;
  return d;
}

static_assert(std::is_same_v<OcpQp<single(aircraft_dims(20))>::Scalar, float>);
static_assert(std::is_same_v<OcpQp<aircraft_dims(20)>::Scalar, double>);

struct Agreement {
  int iterations_double = 0, iterations_float = 0;
  double u_difference = 0.0, u0_difference = 0.0, u_scale = 1.0, objective_difference = 0.0;
};

// Solves the dump at `path` in both precisions (stages as `source` maps them) and compares.
template <Dims dm, class Source>
Agreement solve_both(const std::string& path, Source source, Status& status_double, Status& status_float) {
  constexpr Dims df = single(dm);
  const OcpQpText text = read_ocpqp_text(path);
  auto qd = std::make_unique<OcpQp<dm>>();
  auto qf = std::make_unique<OcpQp<df>>();
  fill_ocp_qp(text, *qd, source);
  fill_ocp_qp(text, *qf, source);
  auto sd = std::make_unique<OcpQpSolution<dm>>();
  auto sf = std::make_unique<OcpQpSolution<df>>();
  auto ipm_d = std::make_unique<RiccatiIpm<dm>>();
  auto ipm_f = std::make_unique<RiccatiIpm<df>>();
  status_double = ipm_d->solve(*qd, *sd);
  status_float = ipm_f->solve(*qf, *sf);
  Agreement a;
  a.iterations_double = ipm_d->stats().iterations;
  a.iterations_float = ipm_f->stats().iterations;
  for (int k = 0; k < dm.N; ++k) {
    const double d = (sf->u[k].template cast<double>() - sd->u[k]).cwiseAbs().maxCoeff();
    a.u_difference = std::max(a.u_difference, d);
    if (k == 0) a.u0_difference = d;
    a.u_scale = std::max(a.u_scale, sd->u[k].cwiseAbs().maxCoeff());
  }
  a.objective_difference = std::abs(static_cast<double>(sf->objective) - sd->objective) /
                           std::max(1.0, std::abs(sd->objective));
  return a;
}

void report(const std::string& name, const Agreement& a) {
  std::printf("%s: iterations double %d float %d; max |u_f - u_d| %.2e (u0 %.2e, control scale %.2e); "
              "relative objective difference %.2e\n",
              name.c_str(), a.iterations_double, a.iterations_float, a.u_difference, a.u0_difference,
              a.u_scale, a.objective_difference);
}

class FloatRtiQp : public ::testing::TestWithParam<const char*> {};

// The closed loop's QPs: the first control (the one applied) within 5e-3 of the controls' scale,
// every control within 2e-2, the objective within 1e-4 relative (measured at worst: u0 2.2e-3,
// every control 1.3e-2, objective 6.7e-5; the float solver stops at 1e-2 in stationarity and
// complementarity, 1e-4 in the dynamics and inequality residuals). The flip's first QP (flip_rti_t00.0.txt, which needs a shifted Cholesky in
// double) is beyond the float solver: it stops at its iteration cap (docs/qp.md, "Precision").
TEST_P(FloatRtiQp, AgreesWithTheDoubleSolverToFloatResolution) {
  constexpr Dims dm{20, 22, 4, 4, 4, 11, 0, 10, 0};
  Status sd = Status::numerical_failure, sf = Status::numerical_failure;
  const Agreement a = solve_both<dm>(std::string(OCPGEN_QP_DATA_DIR "/") + GetParam(), [](int k) { return k; }, sd, sf);
  report(GetParam(), a);
  ASSERT_EQ(sd, Status::success);
  ASSERT_EQ(sf, Status::success);
  EXPECT_LT(a.iterations_float, 50);
  EXPECT_LE(a.u0_difference, 5e-3 * a.u_scale);
  EXPECT_LE(a.u_difference, 2e-2 * a.u_scale);
  EXPECT_LE(a.objective_difference, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Dumps, FloatRtiQp,
                         ::testing::Values("uturn_rti_t00.5.txt", "uturn_rti_t01.5.txt",
                                           "uturn_rti_t02.5.txt"));

TEST(FloatAircraftQp, AgreesWithTheDoubleSolverToFloatResolution) {
  Status sd = Status::numerical_failure, sf = Status::numerical_failure;
  const OcpQpText probe = read_ocpqp_text(aircraft_qp_path());
  const int n_file = static_cast<int>(probe.stages.size()) - 1;
  const Agreement a =
      solve_both<aircraft_dims(20)>(aircraft_qp_path(), [n_file](int k) { return k % n_file; }, sd, sf);
  report("aircraft_N20", a);
  ASSERT_EQ(sd, Status::success);
  ASSERT_EQ(sf, Status::success);
  EXPECT_LE(a.u0_difference, 5e-3 * a.u_scale);
  EXPECT_LE(a.u_difference, 2e-2 * a.u_scale);
  EXPECT_LE(a.objective_difference, 1e-4);
}

}  // namespace
}  // namespace ocpgen::qp::test
