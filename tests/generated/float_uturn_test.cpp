// The aircraft solver generated with PRECISION float (aircraft_f, built from models/aircraft.ocp
// at build time) flies the closed-loop U-turn of sim/scenarios/uturn.scn beside the committed
// double solver, both behind the simulator's RtiController with the aircraft's policy
// (docs/precision.md, where the measured figures are).
#include <aircraft_f_solver.hpp>
#include <aircraft_solver.hpp>

namespace flight {
class FloatAircraftSolver;
namespace detail {
// The model the controller integrates its first guess with: the double one, as the simulator's
// states and parameters are double (rti_controller.hpp's model_of for a generated solver).
::aircraft::Model model_of(const FloatAircraftSolver&);
}  // namespace detail
}  // namespace flight

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "aircraft_rti_policy.hpp"
#include "closed_loop.hpp"
#include "escape_report.hpp"
#include "scenario_file.hpp"
#include "summary.hpp"

namespace flight {

static_assert(std::is_same_v<::aircraft_f::Model::Scalar, float>);
static_assert(::aircraft_f::Model::nx == ::aircraft::Model::nx && ::aircraft_f::Model::np == ::aircraft::Model::np);

// The float solver with the simulator's double interface: states, controls and parameters are
// rounded to float on the way in and widened on the way out; the parameters are kept in double
// (as RtiController writes them) and copied into the solver before every call that reads them.
class FloatAircraftSolver {
 public:
  using Solver = ::aircraft_f::Solver;
  static constexpr int N = Solver::N, nx = Solver::nx, nu = Solver::nu, np = Solver::np;
  using Parameters = std::array<double, np>;

  FloatAircraftSolver() : solver_(std::make_unique<Solver>()) {
    for (auto& p : parameters_) std::copy(::aircraft::Model::default_parameters.begin(),
                                          ::aircraft::Model::default_parameters.end(), p.begin());
    // for measurements (docs/precision.md): OCPGEN_FLOAT_QP="<refinement_steps>,<wide 0|1>,<centring_floor>"
    if (const char* q = std::getenv("OCPGEN_FLOAT_QP")) {
      auto& o = solver_->qp_options();
      int wide = 1;
      std::sscanf(q, "%d,%d,%lf", &o.refinement_steps, &wide, &o.centring_floor);
      o.refinement_wide = wide != 0;
    }
  }

  Parameters& parameters(int k) { return parameters_[k]; }
  ocpgen::RtiOptions& options() { return solver_->options(); }
  ocpgen::SqpOptions& sqp_options() { return solver_->sqp_options(); }
  const ocpgen::RtiStats& stats() const { return solver_->stats(); }
  const Solver::QpSolution& multipliers() const { return solver_->multipliers(); }
  const Solver& solver() const { return *solver_; }

  void set_state_guess(int k, const State& x) { solver_->set_state_guess(k, to_float(x)); }
  void set_control_guess(int k, const Control& u) { solver_->set_control_guess(k, to_float(u)); }
  State state(int k) const { return to_double(solver_->state(k)); }

  ocpgen::Status preparation() {
    sync();
    const ocpgen::Status s = solver_->preparation();
    trace("preparation", s);
    return s;
  }
  ocpgen::Status feedback(const State& x0, Control& u0) {
    sync();
    Solver::Control u{};
    const ocpgen::Status s = solver_->feedback(to_float(x0), u);
    trace("feedback", s);
    u0 = to_double(u);
    return s;
  }
  ocpgen::Status sqp(const State& x0) {
    sync();
    const ocpgen::Status s = solver_->sqp(to_float(x0));
    if (std::getenv("OCPGEN_FLOAT_TRACE"))
      std::printf("  sqp %s: %d iterations, kkt %.3e\n", ocpgen::to_string(s), solver_->sqp_stats().iterations,
                  solver_->sqp_stats().kkt_residual);
    return s;
  }
  void shift() { solver_->shift(); }

 private:
  template <std::size_t n>
  static std::array<float, n> to_float(const std::array<double, n>& a) {
    std::array<float, n> f{};
    for (std::size_t i = 0; i < n; ++i) f[i] = static_cast<float>(a[i]);
    return f;
  }
  template <std::size_t n>
  static std::array<double, n> to_double(const std::array<float, n>& a) {
    std::array<double, n> d{};
    for (std::size_t i = 0; i < n; ++i) d[i] = a[i];
    return d;
  }
  void trace(const char* phase, ocpgen::Status s) const {
    if (!std::getenv("OCPGEN_FLOAT_TRACE")) return;
    const auto& st = solver_->stats();
    std::printf("  %s %s: qp %s, %d iterations, predictor %ld/%ld\n", phase, ocpgen::to_string(s),
                ocpgen::to_string(st.qp_status), st.qp_iterations, st.predictor_feedbacks, st.predictor_fallbacks);
  }
  void sync() {
    for (int k = 0; k <= N; ++k) solver_->parameters(k) = to_float(parameters_[k]);
  }

  std::unique_ptr<Solver> solver_;
  std::array<Parameters, N + 1> parameters_{};
};

namespace {

struct Flight {
  RunRecord run;
  ScenarioSummary summary;
};

template <class Solver>
Flight fly(const Scenario& scenario, Solver& solver, const std::string& name) {
  RtiController<Solver, AircraftRtiPolicy> controller(solver, name);
  Flight f{simulate(scenario, controller), {}};
  WindField wind;
  wind.steady = scenario.wind;
  f.summary = summarize(scenario, f.run, escape_figures(scenario, f.run, wind));
  return f;
}

// The controls' units are those of models/aircraft.ocp (surface rate commands of +-10, thrust
// command 0..1); measured on the final straight at most 1.2e-2 (docs/precision.md): 4x that.
constexpr double kFinalStraightBound = 0.05;

Scenario uturn() { return load_scenario(std::string(OCPGEN_SOURCE_DIR) + "/sim/scenarios/uturn.scn"); }

// The largest |u_float - u_double| of each control over steps [first, end) of both flights.
std::array<double, ::aircraft::Model::nu> largest_control_difference(const RunRecord& a, const RunRecord& b,
                                                                    std::size_t first = 0) {
  std::array<double, ::aircraft::Model::nu> d{};
  const std::size_t steps = std::min(a.steps.size(), b.steps.size());
  for (std::size_t s = first; s < steps; ++s)
    for (int i = 0; i < ::aircraft::Model::nu; ++i)
      d[i] = std::max(d[i], std::abs(a.steps[s].result.u[i] - b.steps[s].result.u[i]));
  return d;
}

void print_trace(const Flight& f, const Flight& d) {
  for (std::size_t s = 0; s < f.run.steps.size(); ++s) {
    const auto& rf = f.run.steps[s].result;
    const auto& rd = d.run.steps[s].result;
    std::printf("step %2zu float status %d (failed %d) qp %2d u %9.4f %9.4f %9.4f %7.4f | double status %d qp %2d u "
                "%9.4f %9.4f %9.4f %7.4f\n",
                s, rf.status, rf.failed_status, rf.qp_iterations, rf.u[0], rf.u[1], rf.u[2], rf.u[3], rd.status,
                rd.qp_iterations, rd.u[0], rd.u[1], rd.u[2], rd.u[3]);
  }
}

// Both flights in one test. With the float QP defaults (one refinement pass per Newton step, the
// centring floor at 1e-2 tol_comp: qp::IpmOptions::defaults<float>) the float flight passes every
// check of the scenario file, the solver-success check included: no real-time iteration ends with a
// non-zero status. Its controls follow the double flight's to the QP's float resolution (measured
// at worst 0.40 of a surface rate command over the turn; docs/precision.md) and agree again on the
// final straight (the last 10 steps).
TEST(FloatUturn, FloatSolverPassesEveryCheckOfTheUturnWithoutASolverFailure) {
  const Scenario scenario = uturn();
  auto double_solver = std::make_unique<::aircraft::Solver>();
  const Flight d = fly(scenario, *double_solver, "nmpc-double");
  FloatAircraftSolver float_solver;
  const Flight f = fly(scenario, float_solver, "nmpc-float");
  if (std::getenv("OCPGEN_FLOAT_TRACE")) print_trace(f, d);

  ASSERT_EQ(f.run.steps.size(), d.run.steps.size());
  EXPECT_FALSE(f.summary.diverged);
  for (const auto& c : f.summary.checks) EXPECT_TRUE(c.passed) << c.check << ": " << c.value;
  EXPECT_EQ(f.summary.nonzero_status, 0);

  const std::size_t steps = f.run.steps.size(), straight = steps - 10;
  const auto whole = largest_control_difference(f.run, d.run);
  const auto final_straight = largest_control_difference(f.run, d.run, straight);
  long qp_f = 0, qp_d = 0;
  for (std::size_t s = 0; s < steps; ++s) {
    qp_f += f.run.steps[s].result.qp_iterations;
    qp_d += d.run.steps[s].result.qp_iterations;
  }
  std::printf("float: %d non-zero statuses; largest |u_float - u_double| over %zu steps: %.3e %.3e %.3e %.3e; "
              "over the last 10: %.3e %.3e %.3e %.3e; QP iterations float %ld, double %ld\n",
              f.summary.nonzero_status, steps, whole[0], whole[1], whole[2], whole[3], final_straight[0],
              final_straight[1], final_straight[2], final_straight[3], qp_f, qp_d);
  for (int i = 0; i < ::aircraft::Model::nu; ++i) EXPECT_LE(final_straight[i], kFinalStraightBound) << "control " << i;
}

}  // namespace
}  // namespace flight
