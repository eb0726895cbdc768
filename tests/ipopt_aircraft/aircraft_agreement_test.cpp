// The project's acceptance tests for correctness on the aircraft: Ipopt's derivative
// checker accepts the exact first derivatives of the aircraft NLP, and the generated solver's full
// SQP converges to Ipopt's optimum in four situations of docs/spec/scenarios.md, with the runtime
// data the simulator gives the controller (sim/control/runtime_data.hpp): straight flight from
// a perturbed trim, the U-turn (envelope rows beyond their backed-off limits), an obstacle on the
// path, and the aileron failure (du_max[0] down to 0.5 deg/s in a steep turn).
#include <gtest/gtest.h>

#include <aircraft_solver.hpp>
#include <cmath>
#include <cstdio>
#include <string>

#include "agreement.hpp"
#include "closed_loop.hpp"
#include "hessian_agreement.hpp"
#include "ocpgen_reference/converged_integration.hpp"
#include "aircraft_rti_policy.hpp"
#include "node_parameters.hpp"
#include "runtime_data.hpp"
#include "scenario_file.hpp"
#include "trim.hpp"

namespace {

using Model = ::aircraft::Model;
using State = std::array<double, Model::nx>;
namespace ref = ocpgen::reference;
using idx = flight::StateIndex;
using agreement::Standing;

// Row numbers of h in models/aircraft.ocp's order.
constexpr int first_envelope_row = 1, envelope_rows = 7, first_obstacle_row = 8;

flight::Scenario load(const std::string& name) {
  return flight::load_scenario(std::string(OCPGEN_SOURCE_DIR) + "/sim/scenarios/" + name + ".scn");
}

// The simulator's runtime data for `now` (node k at now + k dt), and the same data written into
// the parameter vectors exactly as its RTI controller writes them into the generated solver
// (sim/control/rti_controller.hpp).
struct RuntimeData {
  flight::Horizon horizon;
  ref::Parameters<Model> p;
};

RuntimeData runtime_data_at(const flight::Scenario& scenario, double now) {
  RuntimeData out{flight::RuntimeData(scenario).horizon(now), ref::Parameters<Model>(Model::N + 1)};
  for (int k = 0; k <= Model::N; ++k) flight::model_node_data(out.horizon[k]).to_parameters(out.p[k]);
  return out;
}

// The 50 m/s trim banked by `bank` (rad, positive: left wing down) and turned to `heading` (rad,
// counter-clockwise about z) at `position`, with the coordinated turn rate g tan(bank) / V.
State banked_trim(const flight::Trim& trim, const std::array<double, 3>& position, double heading, double bank) {
  State x = trim.state;
  const auto yaw = [heading](const double* a, double* out) {
    const double c = std::cos(heading), s = std::sin(heading);
    const double a0 = a[0], a1 = a[1];
    out[0] = c * a0 - s * a1;
    out[1] = s * a0 + c * a1;
    out[2] = a[2];
  };
  for (int i = 0; i < 3; ++i) x[idx::p + i] = position[i];
  // Bank first (about the body's forward axis), then heading.
  const double cb = std::cos(bank), sb = std::sin(bank);
  std::array<double, 3> e2{}, e3{};
  for (int i = 0; i < 3; ++i) {
    e2[i] = cb * trim.state[idx::e2 + i] - sb * trim.state[idx::e3 + i];
    e3[i] = sb * trim.state[idx::e2 + i] + cb * trim.state[idx::e3 + i];
  }
  yaw(&trim.state[idx::v], &x[idx::v]);
  yaw(&trim.state[idx::e1], &x[idx::e1]);
  yaw(e2.data(), &x[idx::e2]);
  yaw(e3.data(), &x[idx::e3]);
  // Turn rate about the vertical, in body axes: omega_body = R' (0, 0, r).
  const double r = 9.81 * std::tan(bank) / trim.airspeed;
  for (int i = 0; i < 3; ++i) {
    x[idx::omega + i] = r * (i == 0 ? x[idx::e1 + 2] : (i == 1 ? x[idx::e2 + 2] : x[idx::e3 + 2]));
  }
  return x;
}

// The guess: x0 flown forward by the model with the trim controls (surfaces still, trim thrust),
// a trajectory the integrator can follow from any reasonable x0.
ref::Guess<Model> flown_guess(const State& x0, const ref::Parameters<Model>& p, const flight::Trim& trim) {
  ref::Guess<Model> g = ref::constant_guess<Model>(x0);
  ocpgen::Integrator<Model> integrator;
  for (int k = 0; k < Model::N; ++k) {
    g.u[k] = trim.control;
    const ocpgen::Status s = ref::integrate_converged<Model>(integrator, g.x[k].data(), g.u[k].data(), p[k].data(),
                                                             g.x[k + 1].data(), nullptr, nullptr);
    EXPECT_EQ(s, ocpgen::Status::success) << "the guess cannot be flown at interval " << k;
  }
  return g;
}

// The reference of every node as the guess (actuator states and controls at trim), x0 at node 0:
// a point of small cost, so the checker's forward differences of f are not lost to rounding
// (their error is about 2e-16 |f| / 1e-8).
ref::Guess<Model> reference_guess(const State& x0, const RuntimeData& data, const flight::Trim& trim) {
  ref::Guess<Model> g = ref::constant_guess<Model>(x0);
  for (int k = 1; k <= Model::N; ++k) {
    for (int i = 0; i < idx::u1; ++i) g.x[k][i] = data.horizon[k].x_ref[i];
    for (int i = idx::u1; i < Model::nx; ++i) g.x[k][i] = trim.state[i];
  }
  for (int k = 0; k < Model::N; ++k) g.u[k] = trim.control;
  return g;
}

struct Case {
  State x0;
  ref::Parameters<Model> p;
  ref::Guess<Model> guess;
};

Case make_case(const flight::Scenario& scenario, double now, const State& x0, const flight::Trim& trim) {
  const RuntimeData data = runtime_data_at(scenario, now);
  return {x0, data.p, flown_guess(x0, data.p, trim)};
}

// All three obstacle slots near p0, 50 m beside the path, and not yet revealed: the default
// centre 1e5 m away gives obstacle rows near 1e10, and active rows free slacks that Ipopt starts
// at 1e-2, adding 1e4 x 1e-2 each to f (W_obs_l1 = 1e4); either way the forward differences
// (error ~ 2e-16 |value| / 1e-8) are rounding, not derivatives.
flight::Scenario with_obstacles_near(flight::Scenario s, const std::array<double, 3>& p0) {
  s.obstacles.clear();
  for (int j = 0; j < flight::max_obstacles; ++j)
    s.obstacles.push_back({{p0[0] + 80.0 + 40.0 * j, p0[1] + 50.0, p0[2] + 5.0 * j}, 20.0, 1e9});
  return s;
}

struct Outcome {
  ref::Solution<Model> ipopt;
  std::vector<agreement::Row> rows;  // Ipopt's active set
};

// Solves the case with Ipopt and SQP from the same guess and asserts the acceptance criteria.
Outcome expect_sqp_reaches_ipopt(const Case& c, const char* label,
                                 agreement::SqpHessian hessian = agreement::SqpHessian::gauss_newton,
                                 const ref::Options& ipopt_options = agreement::ipopt_options()) {
  Outcome out;
  out.ipopt = ref::solve<Model>(c.x0, c.p, c.guess, ipopt_options);
  EXPECT_TRUE(out.ipopt.converged) << label << ": Ipopt " << out.ipopt.status_name;
  ocpgen::Status status{};
  const auto sqp = agreement::sqp_from<Model>(c.x0, c.p, c.guess, status, hessian);
  EXPECT_EQ(status, ocpgen::Status::success)
      << label << ": SQP status " << static_cast<int>(status) << " after " << sqp->sqp_stats().iterations
      << " iterations, KKT residual " << sqp->sqp_stats().kkt_residual;
  const auto a = agreement::trajectory_of(out.ipopt);
  const auto b = agreement::trajectory_of(*sqp);
  const agreement::Comparison d = agreement::compare<Model>(a, b, c.p);
  std::printf("%s: Ipopt %d iterations %.3f s CPU, f = %.12g; SQP %d iterations (%d with curvature, "
              "%d projected, %d Gauss-Newton fallbacks), KKT %.2e; primal %.2e, objective %.2e, %d active rows, "
              "%zu differ\n",
              label, out.ipopt.iterations, out.ipopt.cpu_time, out.ipopt.objective, sqp->sqp_stats().iterations,
              sqp->sqp_stats().curvature_steps, sqp->sqp_stats().curvature_projections, sqp->sqp_stats().curvature_fallbacks,
              sqp->sqp_stats().kkt_residual, d.primal,
              d.objective, d.active_rows, d.active_set_differences.size());
  EXPECT_NEAR(agreement::objective(a, c.p), out.ipopt.objective, 1e-8 * std::abs(out.ipopt.objective))
      << "the test's objective is not Ipopt's";
  EXPECT_LT(d.primal, 1e-6) << label;
  EXPECT_LT(d.objective, 1e-8) << label;
  for (std::size_t i = 0; i < std::min<std::size_t>(d.active_set_differences.size(), 10); ++i)
    ADD_FAILURE() << label << ": " << d.active_set_differences[i];
  out.rows = agreement::active_set(a, c.p);
  return out;
}

int rows_beyond(const std::vector<agreement::Row>& rows, int first, int count) {
  int n = 0;
  for (int i = first; i < first + count; ++i)
    n += agreement::count(rows, true, i, Standing::above) + agreement::count(rows, true, i, Standing::below);
  return n;
}

class AircraftAgainstIpopt : public testing::Test {
 protected:
  static void SetUpTestSuite() { trim_ = new flight::Trim(flight::wings_level_trim(50.0)); }
  static void TearDownTestSuite() { delete trim_; }
  static const flight::Trim& trim() { return *trim_; }
  static flight::Trim* trim_;
};
flight::Trim* AircraftAgainstIpopt::trim_ = nullptr;

flight::Scenario straight_scenario() {
  flight::Scenario s;
  s.name = "straight";
  s.duration = 30.0;
  s.airspeed = 50.0;
  s.path.add_line(2000.0, s.airspeed);
  return s;
}

// At trim on the straight reference, and 1 s into the U-turn's arc on its banked reference.
TEST_F(AircraftAgainstIpopt, DerivativeCheckerFindsNoErrorsAtTrimAndInABankedTurn) {
  struct Point {
    flight::Scenario scenario;
    double now;
  };
  const Point points[] = {{with_obstacles_near(straight_scenario(), {0.0, 0.0, 0.0}), 0.0},
                          {with_obstacles_near(load("uturn"), {346.0, 16.0, 0.0}), 7.0}};
  for (const Point& point : points) {
    const RuntimeData data = runtime_data_at(point.scenario, point.now);
    State x0 = data.horizon[0].x_ref;
    for (int i = idx::u1; i < Model::nx; ++i) x0[i] = trim().state[i];
    const ref::Guess<Model> at = reference_guess(x0, data, trim());
    std::printf("%s: cost at the check point %.6g\n", point.scenario.name.c_str(),
                agreement::objective<Model>({at.x, at.u}, data.p));
    const ref::DerivativeCheck check = ref::check_derivatives<Model>(x0, data.p, at);
    EXPECT_EQ(check.errors, 0) << point.scenario.name << "\n" << check.log;
  }
}

// The same model functions, integrator and interval on 2 intervals: Ipopt's second-order checker
// compares one Hessian per constraint row with differences of the Jacobian, so its cost grows like
// N^3 (measured: 37 s at N = 4 on a loaded machine).
struct ShortAircraft : Model {
  static constexpr int N = 2;
};

template <class M>
ref::Guess<M> first_nodes(const ref::Guess<Model>& g) {
  return {{g.x.begin(), g.x.begin() + M::N + 1}, {g.u.begin(), g.u.begin() + M::N}};
}

// At trim on the straight reference (obstacles beside the path, as for the first-order check):
// Ipopt's second-order checker accepts the exact Hessian (generated second derivatives and the
// collocation's second-order adjoint, docs/reference.md) there and at the short problem's optimum,
// and on the full horizon the exact Hessian equals central differences of the exact gradient.
TEST_F(AircraftAgainstIpopt, ExactHessianPassesTheSecondOrderCheckerAndEqualsDifferences) {
  const RuntimeData data = runtime_data_at(with_obstacles_near(straight_scenario(), {0.0, 0.0, 0.0}), 0.0);
  State x0 = data.horizon[0].x_ref;
  for (int i = idx::u1; i < Model::nx; ++i) x0[i] = trim().state[i];
  const ref::Guess<Model> at = reference_guess(x0, data, trim());

  const ref::Parameters<ShortAircraft> p_short(data.p.begin(), data.p.begin() + ShortAircraft::N + 1);
  const ref::Guess<ShortAircraft> at_short = first_nodes<ShortAircraft>(at);
  const auto optimum = ref::solve<ShortAircraft>(x0, p_short, at_short, agreement::ipopt_options());
  ASSERT_TRUE(optimum.converged) << optimum.status_name;
  ref::DerivativeTest test;
  test.radius = 1e-3;
  test.second_order = true;
  test.hessian = ref::Hessian::exact;
  for (const ref::Guess<ShortAircraft>& point : {at_short, ref::Guess<ShortAircraft>{optimum.x, optimum.u}}) {
    const ref::DerivativeCheck check = ref::check_derivatives<ShortAircraft>(x0, p_short, point, test);
    EXPECT_EQ(check.errors, 0) << check.log;
    EXPECT_NE(check.log.find("for second derivatives"), std::string::npos) << check.log;
  }

  const auto full = ref::solve<Model>(x0, data.p, at, agreement::ipopt_options());
  ASSERT_TRUE(full.converged) << full.status_name;
  // one random point: a differenced aircraft Hessian costs 136 ms
  const double largest = hessian_agreement::largest_relative_difference<Model>(x0, data.p, full, 1e-2, 10.0, 0.5, 1);
  std::printf("aircraft: largest relative difference exact - finite differences %.2e\n", largest);
  EXPECT_LT(largest, 1e-6);
}

TEST_F(AircraftAgainstIpopt, StraightFlightFromAPerturbedTrim) {
  const State x0 = banked_trim(trim(), {0.0, -5.0, 3.0}, 0.05, 10.0 * M_PI / 180.0);
  const Case c = make_case(straight_scenario(), 0.0, x0, trim());
  const Outcome out = expect_sqp_reaches_ipopt(c, "straight");
  // The next NMPC step's problem: the state one step along the optimal plan, warm-started from the
  // previous solution; reported next to the cold solve (docs/reference.md).
  const auto warm = ref::solve<Model>(out.ipopt.x[1], c.p, out.ipopt, agreement::ipopt_options());
  EXPECT_TRUE(warm.converged) << warm.status_name;
  std::printf("straight, warm-started from the previous solution at x1: Ipopt %d iterations %.3f s CPU\n",
              warm.iterations, warm.cpu_time);
}

// `now` seconds into the U-turn flown in closed loop by the generated RTI controller
// (sim/): the measured state, the runtime data of that instant and the controller's
// shifted plan as the guess. (From the arc's banked reference as the guess, a state no trajectory
// passes through at that speed, the full SQP stops with a QP numerical failure after 4
// iterations at KKT 2.5e4.)
Case uturn_case(double now) {
  const flight::Scenario uturn = load("uturn");
  auto solver = std::make_unique<::aircraft::Solver>();
  flight::AircraftRtiController rti(*solver, "nmpc");
  flight::SimulationOptions options;
  options.duration = now;
  const flight::RunRecord run = flight::simulate(uturn, rti, options);
  EXPECT_FALSE(run.diverged);
  const State x0 = run.samples.back().x;
  const RuntimeData data = runtime_data_at(uturn, now);
  ref::Guess<Model> guess = ref::constant_guess<Model>(x0);
  for (int k = 0; k <= Model::N; ++k) guess.x[k] = solver->state(k);
  for (int k = 0; k < Model::N; ++k) guess.u[k] = solver->control(k);
  return {x0, data.p, guess};
}

int rows_at_a_limit(const std::vector<agreement::Row>& rows, int first, int count) {
  int n = 0;
  for (int i = first; i < first + count; ++i)
    n += agreement::count(rows, true, i, Standing::at_lower) + agreement::count(rows, true, i, Standing::at_upper);
  return n;
}

// 3 s into the arc (radius 75 m at 50 m/s: 3.5 g, beyond the envelope). Measured: Ipopt 25
// iterations, f = 353.754, two envelope rows beyond their limits; the SQP 17-18 iterations (with
// the constraint curvature: 33, every QP with its indefinite blocks projected).
TEST_F(AircraftAgainstIpopt, UTurnWithEnvelopeRowsBeyondTheirLimits) {
  const Outcome out = expect_sqp_reaches_ipopt(uturn_case(9.0), "uturn at 9 s");
  EXPECT_GT(rows_beyond(out.rows, first_envelope_row, envelope_rows), 0) << "no envelope slack is positive";
}

// 1 s into the arc, where Ipopt's optimum (20 iterations, f = 439.156) has seven envelope rows on
// their limits and none beyond. Measured: the Gauss-Newton SQP ends 200 iterations at KKT 0.16
// (primal 5e-2 off, envelope row 4 inside its limit at node 4); with the path rows' curvature it
// agrees in 105 iterations, all but the first with the QP's indefinite node blocks projected
// (nlp/hessian.hpp).
TEST_F(AircraftAgainstIpopt, UTurnOnItsEnvelopeLimitsWithTheConstraintCurvature) {
  const Outcome out = expect_sqp_reaches_ipopt(uturn_case(7.0), "uturn at 7 s, constraint curvature",
                                               agreement::SqpHessian::constraint_curvature);
  EXPECT_GT(rows_at_a_limit(out.rows, first_envelope_row, envelope_rows), 0) << "no envelope row is on its limit";
}

// Trim at x = 200 m, 2 s before the obstacle's front.
State trim_at_200m(const flight::Trim& trim) {
  State x = trim.state;
  x[idx::p] = 200.0;
  return x;
}

// The flown guess with each node's position inside an active inflated ball moved sideways (+y,
// away from the second ball) to the ball's surface, as the RTI controller's obstacle event does
// (aircraft_rti_policy.hpp). From the straight guess the Gauss-Newton SQP, whose Hessian lacks the
// ball rows' curvature (multipliers up to W_obs_l1 = 1e4), converges towards the stationary point
// of flying straight at the ball (measured: f = 10257.8, KKT 5e-6, then leaving it with steps of
// 1e-3), while Ipopt's Hessian has that curvature and turns off it (f = 10199.4).
ref::Guess<Model> cleared_guess(ref::Guess<Model> g, const RuntimeData& data) {
  for (int k = 1; k <= Model::N; ++k) {
    const flight::NodeData& d = data.horizon[k];
    for (int j = 0; j < flight::max_obstacles; ++j) {
      if (d.obstacle_active[j] < 0.5) continue;
      const double R = (1.0 + flight::airframe::eps_obstacle) * d.obstacle_radius[j];
      const double* c = &d.obstacle_center[3 * j];
      const double ax = g.x[k][idx::p] - c[0], az = g.x[k][idx::p + 2] - c[2];
      const double ay = g.x[k][idx::p + 1] - c[1];
      const double across = R * R - ax * ax - az * az;
      if (across > 0.0 && ay * ay < across) g.x[k][idx::p + 1] = c[1] + std::sqrt(across);
    }
  }
  return g;
}

// Even from that guess the NLP has several local minima (which side of which ball): measured,
// both solvers converge, Ipopt to f = 10014.2 and the SQP to f = 10199.4. So the criteria are
// checked where each solver starts from the other's solution. Two things make this case hard
// (measured, docs/reference.md "The obstacle case"):
// - The SQP uses the Lagrangian's Hessian (SqpOptions::hessian = exact). The obstacle's L1
//   weight 1e4 makes the continuity multipliers large, and with Gauss-Newton (and with the path
//   rows' curvature alone) the iteration started at Ipopt's optimum expands each step by 2.1-2.4:
//   that optimum repels full steps, and the line search cannot resolve the decrease below them.
// - Ipopt re-solves without its gradient-based scaling: f ~ 1e4 with gradients ~ 1e4 is scaled by
//   ~1e-2, so tol 1e-10 leaves a nearly constant control (u[19][3], range below the 1e-3 floor)
//   1.4e-8 off, 1.4e-5 by the criterion; unscaled 1.4e-10, 1.4e-7.
TEST_F(AircraftAgainstIpopt, ObstacleOnThePath) {
  const flight::Scenario scenario = load("obstacles");
  const State x0 = trim_at_200m(trim());
  const RuntimeData data = runtime_data_at(scenario, 4.0);
  const ref::Guess<Model> guess = cleared_guess(flown_guess(x0, data.p, trim()), data);
  ocpgen::Status status{};
  const auto sqp = agreement::sqp_from<Model>(x0, data.p, guess, status, agreement::SqpHessian::exact);
  ASSERT_EQ(status, ocpgen::Status::success) << "KKT residual " << sqp->sqp_stats().kkt_residual;
  const ref::Solution<Model> ipopt = ref::solve<Model>(x0, data.p, guess, agreement::ipopt_options());
  ASSERT_TRUE(ipopt.converged) << ipopt.status_name;
  ref::Options unscaled = agreement::ipopt_options();
  unscaled.strings["nlp_scaling_method"] = "none";
  const auto sqp_point = agreement::trajectory_of(*sqp);
  const Outcome at_sqp = expect_sqp_reaches_ipopt({x0, data.p, {sqp_point.x, sqp_point.u}},
                                                  "obstacle, at the SQP's solution",
                                                  agreement::SqpHessian::exact, unscaled);
  const Outcome at_ipopt = expect_sqp_reaches_ipopt({x0, data.p, {ipopt.x, ipopt.u}}, "obstacle, at Ipopt's solution",
                                                    agreement::SqpHessian::exact, unscaled);
  for (const Outcome* out : {&at_sqp, &at_ipopt}) {
    int binding = rows_beyond(out->rows, first_obstacle_row, 3);
    for (int j = 0; j < 3; ++j) binding += agreement::count(out->rows, true, first_obstacle_row + j, Standing::at_lower);
    EXPECT_GT(binding, 0) << "no obstacle row is active";
  }
}

TEST_F(AircraftAgainstIpopt, AileronFailureInASteepTurn) {
  // The failure scenario just after its failure time: a left circle of radius 150 m (bank 59 deg),
  // the aileron rate bound shrinking towards 0.5 deg/s, level flight with free heading asked for.
  const flight::Scenario failure = load("aileron-failure");
  const double t = 8.5, theta = 50.0 * t / 150.0;
  const State x0 = banked_trim(trim(), {150.0 * std::sin(theta), 150.0 - 150.0 * std::cos(theta), 0.0}, theta,
                               std::atan(50.0 * 50.0 / (9.81 * 150.0)));
  const flight::Horizon horizon = runtime_data_at(failure, t).horizon;
  ASSERT_LT(horizon[Model::N].du_max[0], 0.5 * horizon[0].du_max[0]) << "du_max[0] does not shrink";
  const Outcome out = expect_sqp_reaches_ipopt(make_case(failure, t, x0, trim()), "aileron failure");
  const int aileron_at_bound = agreement::count(out.rows, false, 0, Standing::at_lower) +
                               agreement::count(out.rows, false, 0, Standing::at_upper);
  EXPECT_GT(aileron_at_bound, 0) << "the aileron rate bound is never active";
}

}  // namespace
