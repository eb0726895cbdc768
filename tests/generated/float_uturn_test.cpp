// The aircraft solver generated with PRECISION float (aircraft_f, built from models/aircraft.ocp
// at build time) flies the closed-loop U-turn of sim/scenarios/uturn.scn beside the committed
// double solver, both behind the simulator's RtiController with the aircraft's policy: the float
// flight passes every check of the scenario file, and its applied controls stay within a bound of
// the double flight's at every step (docs/precision.md, where the measured figures are).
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
    return solver_->preparation();
  }
  ocpgen::Status feedback(const State& x0, Control& u0) {
    sync();
    Solver::Control u{};
    const ocpgen::Status s = solver_->feedback(to_float(x0), u);
    u0 = to_double(u);
    return s;
  }
  ocpgen::Status sqp(const State& x0) {
    sync();
    return solver_->sqp(to_float(x0));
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

Scenario uturn() { return load_scenario(std::string(OCPGEN_SOURCE_DIR) + "/sim/scenarios/uturn.scn"); }

// The largest |u_float - u_double| of each control over the steps both flights made.
std::array<double, ::aircraft::Model::nu> largest_control_difference(const RunRecord& a, const RunRecord& b) {
  std::array<double, ::aircraft::Model::nu> d{};
  const std::size_t steps = std::min(a.steps.size(), b.steps.size());
  for (std::size_t s = 0; s < steps; ++s)
    for (int i = 0; i < ::aircraft::Model::nu; ++i)
      d[i] = std::max(d[i], std::abs(a.steps[s].result.u[i] - b.steps[s].result.u[i]));
  return d;
}

// Both flights in one test: the U-turn takes a few seconds per precision.
TEST(FloatUturn, FloatSolverFliesTheUturnWithinItsChecksAndNearTheDoubleControls) {
  const Scenario scenario = uturn();
  auto double_solver = std::make_unique<::aircraft::Solver>();
  const Flight d = fly(scenario, *double_solver, "nmpc-double");
  FloatAircraftSolver float_solver;
  const Flight f = fly(scenario, float_solver, "nmpc-float");

  ASSERT_EQ(f.run.steps.size(), d.run.steps.size());
  EXPECT_FALSE(f.summary.diverged);
  for (const auto& c : f.summary.checks) EXPECT_TRUE(c.passed) << c.check << ": " << c.value;
  EXPECT_EQ(f.summary.nonzero_status, 0);

  if (std::getenv("OCPGEN_FLOAT_TRACE"))
    for (std::size_t s = 0; s < f.run.steps.size(); ++s) {
      const auto& rf = f.run.steps[s].result;
      const auto& rd = d.run.steps[s].result;
      std::printf("step %2zu float status %d (failed %d) qp %2d u %9.4f %9.4f %9.4f %7.4f | double status %d qp %2d u %9.4f %9.4f %9.4f %7.4f\n",
                  s, rf.status, rf.failed_status, rf.qp_iterations, rf.u[0], rf.u[1], rf.u[2], rf.u[3], rd.status,
                  rd.qp_iterations, rd.u[0], rd.u[1], rd.u[2], rd.u[3]);
    }
  const auto diff = largest_control_difference(f.run, d.run);
  long qp_f = 0, qp_d = 0;
  std::int64_t time_f = 0, time_d = 0;
  for (std::size_t s = 0; s < f.run.steps.size(); ++s) {
    qp_f += f.run.steps[s].result.qp_iterations;
    qp_d += d.run.steps[s].result.qp_iterations;
    time_f += f.run.steps[s].result.preparation_ns + f.run.steps[s].result.feedback_ns;
    time_d += d.run.steps[s].result.preparation_ns + d.run.steps[s].result.feedback_ns;
  }
  std::printf("float - double, largest |du| per control over %zu steps: %.3e %.3e %.3e %.3e\n",
              f.run.steps.size(), diff[0], diff[1], diff[2], diff[3]);
  std::printf("QP iterations float %ld, double %ld; step time float / double %.3f (this run, loaded host)\n",
              qp_f, qp_d, static_cast<double>(time_f) / static_cast<double>(time_d));
  // The surface commands are radians and the thrust command a fraction (models/aircraft.ocp): a
  // bound of 0.01 rad (0.6 deg) and 0.01 thrust is a few times the difference measured here
  // (docs/precision.md) and well below the actuators' own resolution of a real airframe.
  for (int i = 0; i < ::aircraft::Model::nu; ++i) EXPECT_LE(diff[i], 1e-2) << "control " << i;
}

}  // namespace
}  // namespace flight
