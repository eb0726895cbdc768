// The advanced-step RTI (RtiScheme::advanced_step, rti/advanced_step.hpp) on the inverted
// pendulum with Radau IIA: shift() predicts the state from the applied pair, the feedback's
// tangential predictor agrees with the QP solved again at a perturbed state to first order,
// large deviations, moved iterates, an SQP in between and failed QPs make the feedback solve the
// QP at the measured state (as the standard scheme does, to the last bit), NaN keeps the
// prediction, the closed loop costs what the standard scheme's does, and nothing allocates.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "allocation_counter.hpp"
#include "ocpgen/rti/rti_with_sqp.hpp"
#include "pendulum.hpp"

namespace {

using ocpgen::RtiScheme;
using ocpgen::Status;
using M = test_models::Pendulum<ocpgen::IntegratorKind::radau_iia, 2, 2, 2>;
using Solver = ocpgen::RtiWithSqp<M>;
using State = Solver::State;
using Control = Solver::Control;

std::unique_ptr<Solver> advanced_solver() {
  auto solver = std::make_unique<Solver>();
  solver->options().scheme = RtiScheme::advanced_step;
  return solver;
}

// `steps` real-time iterations in closed loop, the plant the model's own integrator; then one
// more preparation. x becomes the plant's next state, u the last control applied.
void fly(Solver& solver, int steps, State& x, Control& u) {
  ocpgen::Integrator<M> plant;
  for (int step = 0; step < steps; ++step) {
    EXPECT_EQ(solver.preparation(), Status::success);
    EXPECT_EQ(solver.feedback(x, u), Status::success);
    plant.integrate(x.data(), u.data(), M::default_parameters.data(), x.data(), nullptr, nullptr);
    solver.shift();
  }
  EXPECT_EQ(solver.preparation(), Status::success);
}

// A few closed-loop steps from 0.4 rad, so the plan is non-trivial; ends after shift() and
// preparation(), x the plant's next state.
std::unique_ptr<Solver> running_solver(State& x) {
  auto solver = advanced_solver();
  x = {0.4, 0.0};
  Control u{};
  fly(*solver, 4, x, u);
  return solver;
}

// The standard scheme's answer on a copy of the same solver: the QP at x0 on the same
// linearisation.
Control standard_feedback(const Solver& solver, const State& x0) {
  auto copy = std::make_unique<Solver>(solver);
  copy->options().scheme = RtiScheme::standard;
  Control u{};
  EXPECT_EQ(copy->feedback(x0, u), Status::success);
  return u;
}

Control advanced_feedback(const Solver& solver, const State& x0) {
  auto copy = std::make_unique<Solver>(solver);
  Control u{};
  EXPECT_EQ(copy->feedback(x0, u), Status::success);
  return u;
}

TEST(AdvancedStep, ShiftPutsTheStatePredictedFromTheAppliedPairAtNodeZero) {
  auto solver = advanced_solver();
  const State x{0.3, -0.2};
  Control u{};
  ASSERT_EQ(solver->preparation(), Status::success);
  ASSERT_EQ(solver->feedback(x, u), Status::success);
  const State x_planned = solver->state(1);
  solver->shift();
  State expected{};
  ocpgen::Integrator<M> model;
  ASSERT_EQ(model.integrate(x.data(), u.data(), M::default_parameters.data(), expected.data(), nullptr, nullptr),
            Status::success);
  for (int i = 0; i < M::nx; ++i) EXPECT_NEAR(solver->state(0)[i], expected[i], 1e-9);
  EXPECT_NE(solver->state(0), x_planned) << "the plan's x_1 is the QP's linear prediction, not the integration";
}

TEST(AdvancedStep, TheStandardSchemeShiftKeepsThePlannedState) {
  auto solver = std::make_unique<Solver>();
  solver->options().scheme = RtiScheme::standard;
  Control u{};
  ASSERT_EQ(solver->preparation(), Status::success);
  ASSERT_EQ(solver->feedback({0.3, -0.2}, u), Status::success);
  const State x_planned = solver->state(1);
  solver->shift();
  EXPECT_EQ(solver->state(0), x_planned);
  EXPECT_EQ(solver->stats().predictor_feedbacks + solver->stats().predictor_fallbacks, 0);
}

TEST(AdvancedStep, AtThePredictionTheFeedbackIsThePreparedQpsControl) {
  State x{};
  auto solver = running_solver(x);
  const State x_pred = solver->state(0);
  const long solves = solver->stats().qp_solves;
  const Control u = advanced_feedback(*solver, x_pred);
  const Control u_qp = standard_feedback(*solver, x_pred);
  EXPECT_NEAR(u[0], u_qp[0], 1e-12);
  EXPECT_EQ(solver->stats().qp_solves, solves);
}

// u(x_pred + eps d) from the predictor against the QP solved there on the same linearisation:
// while the active set stays, that QP's solution is linear in x0, so the two differ only by the
// gain's inexactness (the interior-point weights of the last factorisation, not the limit at
// the solution): a fixed small fraction of the change the predictor accounts for, at any eps.
TEST(AdvancedStep, TangentialPredictorAgreesWithTheQpAtAPerturbedState) {
  State x{};
  auto solver = running_solver(x);
  const State x_pred = solver->state(0);
  const Control u0 = advanced_feedback(*solver, x_pred);
  ASSERT_LT(std::abs(u0[0]), 0.5 * M::default_parameters[1]) << "the control bound must be inactive";
  const State d{0.6, -1.0};
  for (const double eps : {1e-2, 1e-3, 1e-4}) {
    const State x0{x_pred[0] + eps * d[0], x_pred[1] + eps * d[1]};
    const Control u_pred = advanced_feedback(*solver, x0);
    const Control u_qp = standard_feedback(*solver, x0);
    const double change = std::abs(u_qp[0] - u0[0]);
    EXPECT_GT(change, eps) << "the perturbation moves the control";
    EXPECT_LT(std::abs(u_pred[0] - u_qp[0]), 1e-4 * change) << "eps " << eps;
  }
}

TEST(AdvancedStep, LargeDeviationSolvesTheQpAtTheMeasuredState) {
  State x{};
  auto solver = running_solver(x);
  const State far{solver->state(0)[0] + 0.3, solver->state(0)[1]};
  const Control expected = standard_feedback(*solver, far);
  const long fallbacks = solver->stats().predictor_fallbacks, solves = solver->stats().qp_solves;
  Control u{};
  ASSERT_EQ(solver->feedback(far, u), Status::success);
  EXPECT_EQ(u, expected);
  EXPECT_EQ(solver->stats().predictor_fallbacks, fallbacks + 1);
  EXPECT_EQ(solver->stats().qp_solves, solves + 1);
  EXPECT_GT(solver->stats().prediction_deviation, solver->options().max_prediction_deviation);
}

TEST(AdvancedStep, NanStateGivesTheSafeControlAndKeepsThePrediction) {
  State x{};
  auto solver = running_solver(x);
  const double safe = solver->control(0)[0];
  const Control expected = advanced_feedback(*solver, x);
  Control u{123.0};
  EXPECT_EQ(solver->feedback({NAN, x[1]}, u), Status::nonfinite_input);
  EXPECT_EQ(u[0], safe);
  const long solves = solver->stats().qp_solves, answered = solver->stats().predictor_feedbacks;
  EXPECT_EQ(solver->feedback(x, u), Status::success);
  EXPECT_EQ(u, expected);
  EXPECT_EQ(solver->stats().qp_solves, solves);
  EXPECT_EQ(solver->stats().predictor_feedbacks, answered + 1);
  solver->shift();
  for (int i = 0; i < M::nx; ++i) EXPECT_TRUE(std::isfinite(solver->state(0)[i]));
}

TEST(AdvancedStep, AMovedIterateMakesTheFeedbackSolveTheQpAtTheMeasuredState) {
  State x{};
  auto solver = running_solver(x);
  solver->set_state_guess(5, solver->state(5));
  const long fallbacks = solver->stats().predictor_fallbacks, solves = solver->stats().qp_solves;
  Control u{};
  ASSERT_EQ(solver->feedback(x, u), Status::success);
  EXPECT_EQ(solver->stats().predictor_fallbacks, fallbacks + 1);
  EXPECT_EQ(solver->stats().qp_solves, solves + 1) << "one QP, at x0, after feedback's own preparation";
  EXPECT_EQ(solver->state(0), x);
}

// An SQP between the preparation and the feedback leaves its own QP in the NLP layer (its last
// linearisation): the feedback must not take the prepared control from it.
TEST(AdvancedStep, AnSqpAfterThePreparationMakesTheFeedbackSolveTheQp) {
  State x{};
  auto solver = running_solver(x);
  ASSERT_EQ(solver->sqp(x), Status::success);
  const long fallbacks = solver->stats().predictor_fallbacks;
  const Control expected = standard_feedback(*solver, x);
  Control u{};
  ASSERT_EQ(solver->feedback(x, u), Status::success);
  EXPECT_EQ(solver->stats().predictor_fallbacks, fallbacks + 1);
  EXPECT_EQ(u, expected);
  // after the SQP the iterate is at x: the next preparation's QP is at the measured state
  solver->set_state_guess(0, x);
  ASSERT_EQ(solver->sqp(x), Status::success);
  ASSERT_EQ(solver->preparation(), Status::success);
  ASSERT_EQ(solver->feedback(x, u), Status::success);
  EXPECT_LT(solver->stats().prediction_deviation, 1e-12);
  EXPECT_EQ(solver->stats().predictor_fallbacks, fallbacks + 1);
}

TEST(AdvancedStep, AFailedPreparationQpFallsBackToTheFeedbackQp) {
  State x{};
  auto solver = running_solver(x);
  solver->options().qp_max_iterations = 1;
  solver->options().accept_capped_qp = false;
  ASSERT_EQ(solver->preparation(), Status::success) << "the linearisation itself succeeded";
  const double safe = solver->control(0)[0];
  const long fallbacks = solver->stats().predictor_fallbacks, solves = solver->stats().qp_solves;
  Control u{};
  EXPECT_EQ(solver->feedback(x, u), Status::max_iterations);
  EXPECT_EQ(u[0], safe);
  EXPECT_EQ(solver->stats().predictor_fallbacks, fallbacks + 1);
  EXPECT_EQ(solver->stats().qp_solves, solves + 1);
}

// The plant a finer RK4 than the controller's Radau: the prediction is off by the model error.
double closed_loop_cost(RtiScheme scheme, long& fallbacks) {
  using Plant = test_models::Pendulum<ocpgen::IntegratorKind::explicit_rk4, 4, 20>;
  auto solver = std::make_unique<Solver>();
  solver->options().scheme = scheme;
  ocpgen::Integrator<Plant> plant;
  State x{0.6, 0.0};
  Control u{};
  double cost = 0.0;
  for (int step = 0; step < 100; ++step) {
    EXPECT_EQ(solver->preparation(), Status::success);
    EXPECT_EQ(solver->feedback(x, u), Status::success);
    cost += 10.0 * x[0] * x[0] + x[1] * x[1] + 0.1 * u[0] * u[0];
    plant.integrate(x.data(), u.data(), Plant::default_parameters.data(), x.data(), nullptr, nullptr);
    solver->shift();
  }
  EXPECT_LT(std::abs(x[0]), 1e-3);
  fallbacks = solver->stats().predictor_fallbacks;
  return cost;
}

TEST(AdvancedStep, ClosedLoopCostsWhatTheStandardSchemesDoes) {
  long fallbacks = 0, unused = 0;
  const double advanced = closed_loop_cost(RtiScheme::advanced_step, fallbacks);
  const double standard = closed_loop_cost(RtiScheme::standard, unused);
  EXPECT_NEAR(advanced / standard, 1.0, 0.01);
  EXPECT_EQ(fallbacks, 1) << "the first step only: the cold iterate is at the origin, x0 at 0.6 rad";
}

TEST(AdvancedStep, NoAllocationInAnyPhase) {
  auto solver = advanced_solver();
  State x{0.3, 0.0};
  Control u{};
  const long before = ocpgen::testing::allocation_count();
  auto probe = std::make_unique<int>(1);  // the counter is live
  ASSERT_EQ(ocpgen::testing::allocation_count() - before, 1);
  probe.reset();
  fly(*solver, 5, x, u);
  EXPECT_EQ(solver->feedback({NAN, 0.0}, u), Status::nonfinite_input);
  EXPECT_EQ(solver->feedback({x[0] + 0.3, x[1]}, u), Status::success);  // the fallback
  EXPECT_EQ(ocpgen::testing::allocation_count() - before, 1);
  EXPECT_GT(solver->stats().predictor_feedbacks, 0);
  EXPECT_GT(solver->stats().predictor_fallbacks, 0);
}

}  // namespace
