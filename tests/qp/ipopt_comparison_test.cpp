// RiccatiIpm against Ipopt on the same QP written in full space, on random OCP QPs of several sizes
// and kinds: well-posed, degenerate (singular Hessian, weakly active bounds), many active bounds,
// active soft rows. Also checks the KKT conditions of RiccatiIpm's primal-dual solution directly.
#include <gtest/gtest.h>

#include <memory>

#include "full_space_qp.hpp"
#include "ipopt_qp.hpp"
#include "kkt_check.hpp"
#include "ocpgen/qp/riccati_ipm.hpp"
#include "random_ocp_qp.hpp"

namespace ocpgen::qp::test {
namespace {

constexpr Dims kSmall{5, 3, 2, 2, 1, 2, 1, 1, 1};
constexpr Dims kMedium{12, 6, 3, 3, 2, 3, 2, 2, 1};
constexpr Dims kBoxesOnly{8, 4, 2, 4, 2, 0, 0, 0, 0};
constexpr Dims kUnconstrained{6, 3, 1, 0, 0, 0, 0, 0, 0};

template <Dims dm>
struct Instance {
  std::unique_ptr<OcpQp<dm>> qp = std::make_unique<OcpQp<dm>>();
  std::unique_ptr<OcpQpSolution<dm>> sol = std::make_unique<OcpQpSolution<dm>>();
  std::unique_ptr<RiccatiIpm<dm>> solver = std::make_unique<RiccatiIpm<dm>>();
};

// Turns every inactive state box at the Ipopt optimum into a weakly active one: its nearer bound
// is moved onto the optimal value, which leaves the optimum unchanged with a zero multiplier.
template <Dims dm>
int make_weakly_active(OcpQp<dm>& qp, const IpoptQpResult& ref) {
  using L = FullSpaceLayout<dm>;
  int moved = 0;
  for (int k = 1; k <= dm.N; ++k) {
    for (int i = 0; i < dm.nbx; ++i) {
      const int j = L::x(k) + qp.idxbx[k](i);
      const double v = ref.z(j);
      if (ref.z_lower(j) > 1e-6 || ref.z_upper(j) > 1e-6) continue;
      if (v - qp.lbx[k](i) < 1e-4 || qp.ubx[k](i) - v < 1e-4) continue;
      (v - qp.lbx[k](i) < qp.ubx[k](i) - v ? qp.lbx[k](i) : qp.ubx[k](i)) = v;
      ++moved;
    }
  }
  return moved;
}

// unique: the QP is strictly convex and not degenerate, so primal and duals must both agree.
template <Dims dm>
void expect_matches_ipopt(const OcpQp<dm>& qp, const OcpQpSolution<dm>& sol,
                          const IpoptQpResult& ref, bool unique) {
  using L = FullSpaceLayout<dm>;
  ASSERT_TRUE(ref.solved);
  EXPECT_NEAR(sol.objective, ref.objective, 1e-8 * std::max(1.0, std::abs(ref.objective)));
  if (!unique) return;
  double primal = 0.0, dual = 0.0;
  for (int k = 0; k < dm.N; ++k) {
    primal = std::max(primal, (sol.u[k] - ref.z.segment(L::u(k), dm.nu)).cwiseAbs().maxCoeff());
    primal = std::max(primal, (sol.x[k + 1] - ref.z.segment(L::x(k + 1), dm.nx)).cwiseAbs().maxCoeff());
    // Ipopt's lambda multiplies x_{k+1} - A x - B u, ours A x + B u + b - x_{k+1}
    dual = std::max(dual, (sol.pi[k] + ref.lambda.segment(L::dyn(k), dm.nx)).cwiseAbs().maxCoeff());
    for (int i = 0; i < dm.nbu; ++i) {
      const int j = L::u(k) + qp.idxbu[k](i);
      dual = std::max({dual, std::abs(sol.lam_lbu[k](i) - ref.z_lower(j)),
                       std::abs(sol.lam_ubu[k](i) - ref.z_upper(j))});
    }
    for (int i = 0; i < dm.ng; ++i)
      dual = std::max({dual, std::abs(sol.lam_lg[k](i) + ref.lambda(L::lower_row(k) + i)),
                       std::abs(sol.lam_ug[k](i) - ref.lambda(L::upper_row(k) + i))});
  }
  EXPECT_LE(primal, 1e-6);
  EXPECT_LE(dual, 1e-5);
}

template <Dims dm>
void compare_with_ipopt(unsigned seed, const RandomQpShape& shape, bool degenerate) {
  SCOPED_TRACE(testing::Message() << "seed " << seed);
  Instance<dm> in;
  RandomOcpQp<dm>(seed).fill(*in.qp, shape);
  IpoptQpResult ref = solve_with_ipopt(to_full_space(*in.qp));
  ASSERT_TRUE(ref.solved);
  // Moving inactive bounds onto the optimum keeps the optimal value: ref stays the reference for
  // it. Ipopt itself may fail on the weakly active QP (seeds 23, 24), and with a singular Hessian
  // the optimal primal set need not be a point (seed 21: 4e-5 apart at equal objective, both
  // KKT points), so the degenerate cases are judged by the objective and the KKT check only.
  if (degenerate && dm.nbx > 0) {
    EXPECT_GT(make_weakly_active(*in.qp, ref), 0);
  }
  ASSERT_EQ(in.solver->solve(*in.qp, *in.sol), Status::success);
  const KktViolation v = kkt_violation(*in.qp, *in.sol);
  EXPECT_LE(v.stationarity, 1e-7);
  EXPECT_LE(v.primal, 1e-8);
  EXPECT_LE(v.complementarity, 1e-7);
  EXPECT_LE(v.sign, 0.0);
  expect_matches_ipopt(*in.qp, *in.sol, ref, !degenerate);
}

TEST(IpoptComparison, WellPosed) {
  const RandomQpShape shape{.bound_width_min = 0.5, .bound_width_max = 2.0};
  for (unsigned seed = 1; seed <= 4; ++seed) {
    compare_with_ipopt<kSmall>(seed, shape, false);
    compare_with_ipopt<kMedium>(seed, shape, false);
    compare_with_ipopt<kBoxesOnly>(seed, shape, false);
    compare_with_ipopt<kUnconstrained>(seed, shape, false);
  }
}

TEST(IpoptComparison, ManyActiveBounds) {
  const RandomQpShape shape{.bound_width_min = 0.01, .bound_width_max = 0.2, .linear_cost = 10.0};
  for (unsigned seed = 11; seed <= 14; ++seed) {
    compare_with_ipopt<kSmall>(seed, shape, false);
    compare_with_ipopt<kMedium>(seed, shape, false);
    compare_with_ipopt<kBoxesOnly>(seed, shape, false);
  }
}

TEST(IpoptComparison, DegenerateSingularHessianAndWeaklyActive) {
  const RandomQpShape shape{.bound_width_min = 0.2, .bound_width_max = 1.0, .singular_hessian = true};
  for (unsigned seed = 21; seed <= 24; ++seed) {
    compare_with_ipopt<kSmall>(seed, shape, true);
    compare_with_ipopt<kMedium>(seed, shape, true);
    compare_with_ipopt<kBoxesOnly>(seed, shape, true);
  }
}

TEST(IpoptComparison, ActiveSoftRows) {
  const RandomQpShape shape{.bound_width_min = 0.01, .bound_width_max = 0.1, .linear_cost = 5.0,
                            .l1_weight_max = 0.05};
  for (unsigned seed = 31; seed <= 34; ++seed) {
    compare_with_ipopt<kSmall>(seed, shape, false);
    compare_with_ipopt<kMedium>(seed, shape, false);
  }
}

// The soft rows of ActiveSoftRows really end up active (otherwise that test proves little).
TEST(IpoptComparison, SoftRowsAreActive) {
  const RandomQpShape shape{.bound_width_min = 0.01, .bound_width_max = 0.1, .linear_cost = 5.0,
                            .l1_weight_max = 0.05};
  Instance<kMedium> in;
  RandomOcpQp<kMedium>(31).fill(*in.qp, shape);
  ASSERT_EQ(in.solver->solve(*in.qp, *in.sol), Status::success);
  int active = 0;
  for (int k = 0; k < kMedium.N; ++k)
    active += (in.sol->sl[k].array() > 1e-6).count() + (in.sol->su[k].array() > 1e-6).count();
  EXPECT_GT(active, 3);
}

}  // namespace
}  // namespace ocpgen::qp::test
