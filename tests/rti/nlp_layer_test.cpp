// The NLP layer's parts on their own (nlp/): the iterate's shift and step, the value-only
// evaluation against the model's formulas written out, the layer's state through a linearisation,
// and the Hessian ladder's steps. Every nlp/ header is also compiled alone (CMakeLists.txt).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "ocpgen/nlp/evaluation.hpp"
#include "ocpgen/nlp/iterate.hpp"
#include "ocpgen/nlp/ocp_nlp.hpp"
#include "ocpgen/nlp/regularisation.hpp"
#include "speed_limit.hpp"

namespace {

using M = test_models::SpeedLimit;
using ocpgen::Status;
namespace nlp = ocpgen::nlp;

TEST(NlpIterate, ShiftMovesEveryStageForwardAndKeepsTheLast) {
  nlp::Iterate<M> it;
  for (int k = 0; k <= M::N; ++k) it.x[k] = {double(k), -double(k)};
  for (int k = 0; k < M::N; ++k) {
    it.u[k] = {10.0 * k};
    it.multipliers.pi[k](0) = k;
  }
  it.shift();
  EXPECT_EQ(it.x[0][0], 1.0);
  EXPECT_EQ(it.x[M::N - 1][0], M::N);
  EXPECT_EQ(it.x[M::N][0], M::N) << "duplicated: the caller integrates the new last interval";
  EXPECT_EQ(it.u[0][0], 10.0);
  EXPECT_EQ(it.u[M::N - 1][0], 10.0 * (M::N - 1));
  EXPECT_EQ(it.multipliers.pi[0](0), 1.0);
  EXPECT_EQ(it.multipliers.pi[M::N - 1](0), M::N - 1.0);
}

TEST(NlpIterate, PointAlongStepIsTheIteratePlusAlphaTimesTheStep) {
  nlp::Iterate<M> it;
  typename nlp::Iterate<M>::Multipliers step;
  nlp::zero_solution(step);
  for (int k = 0; k <= M::N; ++k) {
    it.x[k] = {1.0, 2.0};
    step.x[k] << 4.0, -8.0;
  }
  for (int k = 0; k < M::N; ++k) step.u[k](0) = 2.0;
  typename nlp::Iterate<M>::States x;
  typename nlp::Iterate<M>::Controls u;
  it.point_along_step(step, 0.25, x, u);
  EXPECT_EQ(x[3][0], 2.0);
  EXPECT_EQ(x[3][1], 0.0);
  EXPECT_EQ(u[5][0], 0.5);
  EXPECT_EQ(it.x[3][0], 1.0) << "the iterate itself is not moved";
}

TEST(NlpEvaluation, StageValueIsLeastSquaresPlusSoftPenaltyAndHardViolations) {
  // h = v^2 within [-1, 1], soft (L1 p[1], L2 slack_l2); |u| <= 100 hard; r = (v - v_ref, u).
  const auto p = M::default_parameters;
  const std::array<double, M::nx> x{0.0, 3.0};
  const std::array<double, M::nu> u{101.0};
  nlp::NlpValue v;
  nlp::add_stage_value<M>(v, x.data(), u.data(), p.data());
  const double ls = 0.5 * M::w_v * (3.0 - p[0]) * (3.0 - p[0]) + 0.5 * M::w_u * 101.0 * 101.0;
  const double excess = 9.0 - 1.0;
  const double soft = p[1] * excess + 0.5 * M::slack_l2 * excess * excess;
  EXPECT_DOUBLE_EQ(v.least_squares, ls);
  EXPECT_DOUBLE_EQ(v.soft_penalty, soft);
  EXPECT_DOUBLE_EQ(v.objective, ls + soft);
  EXPECT_DOUBLE_EQ(v.infeasibility, 1.0) << "the control 1 beyond its bound";
  const std::array<double, M::nx> fast{0.0, 12.0};
  nlp::add_state_box_value<M>(v, fast.data(), p.data());
  EXPECT_DOUBLE_EQ(v.infeasibility, 3.0) << "v 2 beyond its bound 10";
}

TEST(NlpEvaluation, PenaltyAndViolationVanishInsideTheBounds) {
  EXPECT_EQ(nlp::soft_penalty(0.5, -1.0, 1.0, 3.0, 3.0, 1.0, 1.0), 0.0);
  EXPECT_EQ(nlp::violation(0.5, -1.0, 1.0), 0.0);
  EXPECT_EQ(nlp::violation(-3.0, -1.0, 1.0), 2.0);
  EXPECT_EQ(nlp::soft_slot(M::idxsh, 0), 0);
  EXPECT_EQ(nlp::soft_slot(M::idxsh, 1), -1);
}

TEST(NlpState, ALinearisationPreparesTheQpAndAMoveMakesItStale) {
  auto nlp_ = std::make_unique<nlp::OcpNlp<M>>();
  nlp::QpCounters counters;
  const std::array<double, M::nx> x0{0.0, 0.0};
  EXPECT_FALSE(nlp_->state.prepared());
  EXPECT_TRUE(std::isinf(nlp_->kkt_residual(x0)));
  ASSERT_EQ(nlp_->linearise(nlp::HessianMode::gauss_newton, 0.0, counters), Status::success);
  EXPECT_EQ(nlp_->state.qp, nlp::QpState::gauss_newton);
  EXPECT_TRUE(std::isfinite(nlp_->kkt_residual(x0)));
  nlp_->shift();
  EXPECT_FALSE(nlp_->state.prepared());
  nlp_->iterate.x[4][1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(nlp_->linearise(nlp::HessianMode::gauss_newton, 0.0, counters), Status::nonfinite_input);
  EXPECT_FALSE(nlp_->state.prepared());
  nlp_->state.finished(Status::nonfinite_input);
  EXPECT_EQ(nlp_->state.warm, nlp::WarmStarts::discard);
  nlp_->settle_warm_starts();
  EXPECT_EQ(nlp_->state.warm, nlp::WarmStarts::usable);
}

TEST(NlpRegularisation, TheLadderStepsFromCurvatureToProjectedToGaussNewton) {
  // Lower multipliers of 10 on the never-binding lower side -1 <= v^2: curvature -20 in v.
  auto nlp_ = std::make_unique<nlp::OcpNlp<M>>();
  for (int k = 0; k < M::N; ++k) nlp_->iterate.multipliers.lam_lg[k](0) = 10.0;
  nlp::QpCounters counters;
  ASSERT_EQ(nlp_->linearise(nlp::HessianMode::constraint_curvature, 0.0, counters), Status::success);
  EXPECT_EQ(nlp_->state.qp, nlp::QpState::curvature);
  EXPECT_DOUBLE_EQ(nlp_->qp.Q[3](1, 1), M::w_v - 20.0);
  ASSERT_TRUE(nlp::weaken_hessian(*nlp_, 0.0, counters));
  EXPECT_EQ(nlp_->state.qp, nlp::QpState::curvature_projected);
  EXPECT_EQ(counters.curvature_projections, 1);
  EXPECT_NEAR(nlp_->qp.Q[3](1, 1), 0.0, 1e-12) << "the negative eigenvalue projected to 0";
  ASSERT_TRUE(nlp::weaken_hessian(*nlp_, 0.0, counters));
  EXPECT_EQ(nlp_->state.qp, nlp::QpState::gauss_newton);
  EXPECT_EQ(counters.curvature_fallbacks, 1);
  EXPECT_DOUBLE_EQ(nlp_->qp.Q[3](1, 1), M::w_v);
  EXPECT_FALSE(nlp::weaken_hessian(*nlp_, 0.0, counters)) << "Gauss-Newton is the last rung";
}

}  // namespace
