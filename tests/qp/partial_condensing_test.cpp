// PartialCondensingIpm against RiccatiIpm on the full QP: the same primal-dual solution (x, u, pi,
// multipliers, slacks, objective) to the interior-point tolerance for block sizes M = 1 (the
// identity), 2, 4, 5 on the stored aircraft QPs and on random feasible QPs; the first-stage gain
// against a finite difference of the solution in x0; NaN data gives a status and a finite
// solution; warm starts; no allocation. A block size that does not divide N is a compile error
// (condensed_dims' static_assert): PartialCondensingIpm<aircraft_dims(20), 3> does not compile.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "ocp_qp_text.hpp"
#include "ocpgen/qp/partial_condensing_ipm.hpp"
#include "random_ocp_qp.hpp"

namespace ocpgen::qp::test {
namespace {

constexpr Dims kAircraft = aircraft_dims(20);
constexpr Dims kAircraftRti{20, 22, 4, 4, 4, 11, 0, 10, 0};
constexpr Dims kRandom{20, 6, 3, 3, 2, 3, 2, 2, 1};

// The solution's fields in for_each_field's order, each as (name, values).
template <Dims dm>
std::vector<std::pair<std::string, Eigen::VectorXd>> flatten(const OcpQpSolution<dm>& s) {
  std::vector<std::pair<std::string, Eigen::VectorXd>> out;
  for_each_field(s, [&out](const FieldTag& tag, const auto& v) {
    out.emplace_back(tag.name, Eigen::Map<const Eigen::VectorXd>(v.data(), v.size()));
  });
  return out;
}

struct Difference {
  double primal = 0.0, pi = 0.0, lam = 0.0;  // max abs difference by family
  double primal_scale = 1.0, dual_scale = 1.0;  // max(1, max abs entry) of the reference
};

template <Dims dm>
Difference difference(const OcpQpSolution<dm>& a, const OcpQpSolution<dm>& ref) {
  const auto fa = flatten(a), fr = flatten(ref);
  Difference d;
  for (std::size_t i = 0; i < fa.size(); ++i) {
    const std::string& name = fa[i].first;
    const double diff = (fa[i].second - fr[i].second).template lpNorm<Eigen::Infinity>();
    const double size = fr[i].second.template lpNorm<Eigen::Infinity>();
    const bool dual = name.rfind("lam", 0) == 0 || name == "pi";
    (dual ? d.dual_scale : d.primal_scale) = std::max(dual ? d.dual_scale : d.primal_scale, size);
    double& slot = name == "pi" ? d.pi : (name.rfind("lam", 0) == 0 ? d.lam : d.primal);
    slot = std::max(slot, diff);
  }
  return d;
}

// Solves qp with RiccatiIpm and with PartialCondensingIpm<dm, M>; both must converge to the same
// solution. The tolerances are the IPM's 1e-8 residuals through the QP's conditioning.
template <Dims dm, int M>
void expect_same_solution(const OcpQp<dm>& qp, const char* label, double rel_tol = 1e-6) {
  auto full = std::make_unique<RiccatiIpm<dm>>();
  auto cond = std::make_unique<PartialCondensingIpm<dm, M>>();
  auto ref = std::make_unique<OcpQpSolution<dm>>();
  auto sol = std::make_unique<OcpQpSolution<dm>>();
  ASSERT_EQ(full->solve(qp, *ref), Status::success) << label;
  ASSERT_EQ(cond->solve(qp, *sol), Status::success) << label << " M = " << M;
  const Difference d = difference(*sol, *ref);
  EXPECT_LE(d.primal, rel_tol * d.primal_scale) << label << " M = " << M;
  EXPECT_LE(d.pi, rel_tol * d.dual_scale) << label << " M = " << M;
  EXPECT_LE(d.lam, rel_tol * d.dual_scale) << label << " M = " << M;
  EXPECT_NEAR(sol->objective, ref->objective, 1e-7 * std::max(1.0, std::abs(ref->objective)))
      << label << " M = " << M;
  std::printf("%s M = %d: %d iterations (full %d), objective %.10g (full %.10g), max diff primal "
              "%.1e (scale %.1e) pi %.1e lam %.1e (scale %.1e)\n",
              label, M, cond->stats().iterations, full->stats().iterations, sol->objective,
              ref->objective, d.primal, d.primal_scale, d.pi, d.lam, d.dual_scale);
}

template <Dims dm>
void expect_same_solution_every_block(const OcpQp<dm>& qp, const char* label) {
  expect_same_solution<dm, 1>(qp, label);
  expect_same_solution<dm, 2>(qp, label);
  expect_same_solution<dm, 4>(qp, label);
  expect_same_solution<dm, 5>(qp, label);
}

std::unique_ptr<OcpQp<kAircraft>> aircraft_qp() {
  auto qp = std::make_unique<OcpQp<kAircraft>>();
  fill_aircraft_qp(read_ocpqp_text(aircraft_qp_path()), *qp);
  return qp;
}

TEST(PartialCondensing, AircraftQpMatchesTheFullSolver) {
  expect_same_solution_every_block(*aircraft_qp(), "aircraft_N20");
}

TEST(PartialCondensing, AircraftRtiQpsMatchTheFullSolver) {
  for (const char* file : {"uturn_rti_t00.5.txt", "uturn_rti_t01.5.txt", "uturn_rti_t02.5.txt",
                           "flip_rti_t00.0.txt"}) {
    auto qp = std::make_unique<OcpQp<kAircraftRti>>();
    fill_ocp_qp(read_ocpqp_text(std::string(OCPGEN_QP_DATA_DIR "/") + file), *qp,
                [](int k) { return k; });
    // one block size: every condensed instantiation costs ~30 s of compilation
    expect_same_solution<kAircraftRti, 4>(*qp, file);
  }
}

TEST(PartialCondensing, RandomFeasibleQpsMatchTheFullSolver) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    auto qp = std::make_unique<OcpQp<kRandom>>();
    RandomQpShape shape;
    shape.l1_weight_max = seed % 2 == 0 ? 0.05 : 1.0;  // even seeds: active soft slacks
    RandomOcpQp<kRandom>(seed).fill(*qp, shape);
    const std::string label = "random seed " + std::to_string(seed);
    expect_same_solution_every_block(*qp, label.c_str());
  }
}

// The condensed gain is the full solver's (both are the derivative of u_0 in x0 with the
// inequalities weighted as at the last iterate), and a central difference of the solution in x0
// reproduces it where the active set does not change.
template <int M>
void expect_gain_is_derivative(const OcpQp<kAircraft>& qp0) {
  auto qp = std::make_unique<OcpQp<kAircraft>>(qp0);
  auto cond = std::make_unique<PartialCondensingIpm<kAircraft, M>>();
  auto full = std::make_unique<RiccatiIpm<kAircraft>>();
  auto sol = std::make_unique<OcpQpSolution<kAircraft>>();
  ASSERT_EQ(full->solve(*qp, *sol), Status::success);
  ASSERT_EQ(cond->solve(*qp, *sol), Status::success);
  const Mat<kAircraft.nu, kAircraft.nx> K = cond->first_stage_gain();
  const double scale = std::max(1.0, K.cwiseAbs().maxCoeff());
  EXPECT_LE((K - full->first_stage_gain()).cwiseAbs().maxCoeff(), 1e-5 * scale) << "M = " << M;
  Mat<kAircraft.nu, kAircraft.nx> fd;
  const double h = 1e-4;
  for (int j = 0; j < kAircraft.nx; ++j) {
    qp->x0 = qp0.x0;
    qp->x0(j) += h;
    ASSERT_EQ(cond->solve(*qp, *sol), Status::success);
    const Vec<kAircraft.nu> up = sol->u[0];
    qp->x0(j) -= 2 * h;
    ASSERT_EQ(cond->solve(*qp, *sol), Status::success);
    fd.col(j) = (up - sol->u[0]) / (2 * h);
  }
  const double err = (K - fd).cwiseAbs().maxCoeff();
  EXPECT_LE(err, 1e-3 * scale) << "M = " << M;
  std::printf("M = %d: max |K - finite difference| %.1e (max |K| %.1e)\n", M, err, scale);
}

TEST(PartialCondensing, FirstStageGainIsTheDerivativeOfTheFirstControl) {
  const auto qp = aircraft_qp();
  expect_gain_is_derivative<1>(*qp);
  expect_gain_is_derivative<2>(*qp);
  expect_gain_is_derivative<4>(*qp);
  expect_gain_is_derivative<5>(*qp);
}

TEST(PartialCondensing, NanDataGivesAStatusAndAFiniteSolution) {
  auto qp = aircraft_qp();
  auto cond = std::make_unique<PartialCondensingIpm<kAircraft, 4>>();
  auto sol = std::make_unique<OcpQpSolution<kAircraft>>();
  qp->Q[6](2, 2) = std::numeric_limits<double>::quiet_NaN();  // an interior stage of a block
  EXPECT_EQ(cond->solve(*qp, *sol), Status::nonfinite_input);
  for (int k = 0; k <= kAircraft.N; ++k) EXPECT_EQ(sol->x[k], qp->x0);
  for (int k = 0; k < kAircraft.N; ++k) EXPECT_TRUE(sol->u[k].isZero() && sol->pi[k].isZero());
  qp = aircraft_qp();
  qp->lbx[7](1) = std::numeric_limits<double>::quiet_NaN();  // an interior box, now a general row
  EXPECT_EQ(cond->solve(*qp, *sol), Status::nonfinite_input);
  EXPECT_TRUE(std::isfinite(sol->objective));
}

TEST(PartialCondensing, WarmStartFromTheSolutionConvergesFasterToTheSameSolution) {
  const auto qp = aircraft_qp();
  auto cond = std::make_unique<PartialCondensingIpm<kAircraft, 4>>();
  auto sol = std::make_unique<OcpQpSolution<kAircraft>>();
  ASSERT_EQ(cond->solve(*qp, *sol), Status::success);
  const int cold = cond->stats().iterations;
  auto cold_sol = std::make_unique<OcpQpSolution<kAircraft>>(*sol);
  cond->options().warm_start = true;
  ASSERT_EQ(cond->solve(*qp, *sol), Status::success);
  EXPECT_LT(cond->stats().iterations, cold);
  const Difference d = difference(*sol, *cold_sol);
  EXPECT_LE(d.primal, 1e-6 * d.primal_scale);
  EXPECT_LE(d.pi, 1e-6 * d.dual_scale);
}

TEST(PartialCondensing, SolveAllocatesNothing) {
  const auto qp = aircraft_qp();
  auto cond = std::make_unique<PartialCondensingIpm<kAircraft, 4>>();
  auto sol = std::make_unique<OcpQpSolution<kAircraft>>();
  auto nan_qp = std::make_unique<OcpQp<kAircraft>>(*qp);
  nan_qp->q[3](0) = std::numeric_limits<double>::quiet_NaN();
  const long before = ocpgen::testing::allocation_count();
  EXPECT_EQ(cond->solve(*qp, *sol), Status::success);
  cond->options().warm_start = true;
  EXPECT_EQ(cond->solve(*qp, *sol), Status::success);
  EXPECT_EQ(cond->solve(*nan_qp, *sol), Status::nonfinite_input);
  EXPECT_EQ(ocpgen::testing::allocation_count(), before);
  auto probe = std::make_unique<double>(1.0);  // the counter does see allocations
  EXPECT_GT(ocpgen::testing::allocation_count(), before);
}

}  // namespace
}  // namespace ocpgen::qp::test
