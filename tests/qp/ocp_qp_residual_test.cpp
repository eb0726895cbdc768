// qp::ocp_qp_residual against the independent checker of kkt_check.hpp on the stored QP dumps:
// at RiccatiIpm's solution and at points perturbed from it (primal and dual entries, slacks kept
// non-negative so that the checker's `primal` and the component's inequality measure the same).
// Also the field visitor: it reaches every entry of the QP and of the solution, terminal twins too.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "kkt_check.hpp"
#include "ocp_qp_text.hpp"
#include "ocpgen/qp/ocp_qp_residual.hpp"
#include "ocpgen/qp/riccati_ipm.hpp"

namespace ocpgen::qp::test {
namespace {

constexpr Dims kAircraft = aircraft_dims(20);
constexpr Dims kRti{20, 22, 4, 4, 4, 11, 0, 10, 0};

// Both sides compute the same sums in different orders (c - lb against lb - sl - c, products in
// another order): rounding of terms up to ~1e6 (multipliers 1e4 times bounds and gradients 1e2).
void expect_close(double component, double checker, const char* what) {
  EXPECT_NEAR(component, checker, 1e-9 * std::max(1.0, std::abs(checker))) << what;
}

template <Dims dm>
void expect_agreement(const OcpQp<dm>& qp, const OcpQpSolution<dm>& s) {
  const KktResidual r = ocp_qp_residual(qp, s);
  const KktViolation v = kkt_violation(qp, s);
  expect_close(r.stationarity, v.stationarity, "stationarity");
  expect_close(std::max(r.equality, r.inequality), v.primal, "primal");
  expect_close(r.complementarity, v.complementarity, "complementarity");
  EXPECT_EQ(r.max(), std::max({r.stationarity, r.equality, r.inequality, r.complementarity}));
}

// Every entry moved by a relative amount of `size`; multipliers of absent sides stay 0 (the
// checker reports them as sign errors, the component has no condition for them) and slacks and
// multipliers stay >= 0.
template <Dims dm>
void perturb(OcpQpSolution<dm>& s, double size, std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  for_each_field(s, [&](const FieldTag& tag, auto& v) {
    const std::string name = tag.name;
    const bool nonnegative = name.rfind("lam_", 0) == 0 || name == "sl" || name == "su";
    for (int i = 0; i < v.size(); ++i) {
      if (nonnegative && v(i) == 0.0) continue;
      v(i) += size * (std::abs(v(i)) + 1.0) * g(rng);
      if (nonnegative) v(i) = std::abs(v(i));
    }
  });
}

template <Dims dm>
void check_dump(const std::string& file, bool repeat_stages) {
  auto qp = std::make_unique<OcpQp<dm>>();
  auto sol = std::make_unique<OcpQpSolution<dm>>();
  auto solver = std::make_unique<RiccatiIpm<dm>>();
  const OcpQpText text = read_ocpqp_text(std::string(OCPGEN_QP_DATA_DIR "/") + file);
  if (repeat_stages) fill_aircraft_qp(text, *qp);
  else fill_ocp_qp(text, *qp, [](int k) { return k; });
  ASSERT_EQ(solver->solve(*qp, *sol), Status::success) << file;
  SCOPED_TRACE(file);
  expect_agreement(*qp, *sol);
  EXPECT_LE(ocp_qp_residual(*qp, *sol).max(), 1e-6);
  std::mt19937 rng(7);
  for (double size : {1e-5, 1e-2, 0.3}) {
    auto point = std::make_unique<OcpQpSolution<dm>>(*sol);
    perturb(*point, size, rng);
    expect_agreement(*qp, *point);
    EXPECT_GT(ocp_qp_residual(*qp, *point).max(), ocp_qp_residual(*qp, *sol).max());
  }
}

TEST(OcpQpResidual, AgreesWithTheCheckerOnTheAircraftQp) {
  check_dump<kAircraft>("aircraft_N20.txt", true);
}

TEST(OcpQpResidual, AgreesWithTheCheckerOnTheClosedLoopDumps) {
  for (const char* f : {"uturn_rti_t00.5.txt", "uturn_rti_t01.5.txt", "uturn_rti_t02.5.txt",
                        "flip_rti_t00.0.txt"})
    check_dump<kRti>(f, false);
}

TEST(OcpQpResidual, ANanMakesItsGroupInfinite) {
  auto qp = std::make_unique<OcpQp<kRti>>();
  auto sol = std::make_unique<OcpQpSolution<kRti>>();
  fill_ocp_qp(read_ocpqp_text(OCPGEN_QP_DATA_DIR "/uturn_rti_t00.5.txt"), *qp, [](int k) { return k; });
  for_each_field(*sol, [](const FieldTag&, auto& v) { v.setZero(); });
  sol->pi[3](0) = std::nan("");
  EXPECT_TRUE(std::isinf(ocp_qp_residual(*qp, *sol).stationarity));
  EXPECT_FALSE(std::isinf(ocp_qp_residual(*qp, *sol).equality));
}

// The visitor's entry count equals the sizes of ocp_qp.hpp's fields (so none is missed), and
// zeroing through it clears the terminal twins as well.
TEST(OcpQpFields, VisitorReachesEveryEntry) {
  constexpr Dims d = kAircraft;
  auto qp = std::make_unique<OcpQp<d>>();
  auto sol = std::make_unique<OcpQpSolution<d>>();
  long entries = 0;
  for_each_field(*qp, [&](const FieldTag&, auto& v) {
    if constexpr (requires { v.lower; }) {  // Q, a packed symmetric block
      v.lower.setOnes();
      entries += v.lower.size();
    } else {
      v.setOnes();
      entries += v.size();
    }
  });
  constexpr long q_entries = d.nx * (d.nx + 1) / 2;
  const long stage = d.nx * d.nx + d.nx * d.nu + d.nx + q_entries + d.nu * d.nx + d.nu * d.nu +
                     d.nx + d.nu + 3 * d.nbx + 3 * d.nbu + d.ng * (d.nx + d.nu + 2) + 5 * d.ns;
  const long terminal = q_entries + d.nx + 3 * d.nbx + d.ngN * (d.nx + 2) + 5 * d.nsN;
  EXPECT_EQ(entries, d.nx + d.N * stage + terminal);
  EXPECT_EQ(qp->CN.sum(), d.ngN * d.nx);
  EXPECT_EQ(qp->zuN.sum(), d.nsN);
  long sol_entries = 0;
  for_each_field(*sol, [&](const FieldTag&, auto& v) {
    v.setOnes();
    sol_entries += v.size();
  });
  const long sol_stage = d.nx + d.nu + d.nx + 2 * d.nbx + 2 * d.nbu + 2 * d.ng + 4 * d.ns;
  EXPECT_EQ(sol_entries, d.N * sol_stage + d.nx + 2 * d.nbx + 2 * d.ngN + 4 * d.nsN);
  for_each_field(*sol, [](const FieldTag&, auto& v) { v.setZero(); });
  EXPECT_EQ(sol->lam_suN.sum() + sol->slN.sum() + sol->x[d.N].sum() + sol->lam_lbx[d.N].sum(), 0.0);
}

}  // namespace
}  // namespace ocpgen::qp::test
