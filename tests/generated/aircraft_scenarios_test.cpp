// The closed-loop results of docs/scenarios.md, asserted on the full scenarios of sim/scenarios
// with the generated aircraft solver behind the simulator's adapter
// (sim/control/aircraft_rti_policy.hpp) and its default remedies: the attitude reference as the
// first iterate, three SQP iterations before the first real-time iteration and ten when an obstacle
// appears (docs/rti.md, "Closed loop on the four scenarios"); each scenario file's own weights
// (envelope slack) apply.
#include <gtest/gtest.h>

#include <aircraft_solver.hpp>
#include <memory>
#include <string>

#include "closed_loop.hpp"
#include "escape_report.hpp"
#include "aircraft_rti_policy.hpp"
#include "scenario_file.hpp"
#include "summary.hpp"

namespace {

flight::ScenarioSummary fly(const std::string& name) {
  const flight::Scenario scenario =
      flight::load_scenario(std::string(OCPGEN_SOURCE_DIR) + "/sim/scenarios/" + name + ".scn");
  auto solver = std::make_unique<::aircraft::Solver>();
  flight::AircraftRtiController controller(*solver, "nmpc");
  const flight::RunRecord run = flight::simulate(scenario, controller);
  flight::WindField wind;
  wind.steady = scenario.wind;
  return flight::summarize(scenario, run, flight::escape_figures(scenario, run, wind));
}

const flight::CheckResult* find_check(const flight::ScenarioSummary& s, const std::string& prefix) {
  for (const auto& c : s.checks)
    if (c.check.rfind(prefix, 0) == 0) return &c;
  return nullptr;
}

// Every check of the scenario file passed, no divergence, every solver status zero.
void expect_every_check_passes(const flight::ScenarioSummary& s) {
  EXPECT_FALSE(s.diverged);
  for (const auto& c : s.checks) EXPECT_TRUE(c.passed) << c.check << ": " << c.value;
  EXPECT_EQ(s.nonzero_status, 0);
}

// Heading reversed and within 10 m of the final straight, envelope within the physical limits
// + 2 %, every status zero: the scenario file's checks.
TEST(AircraftScenarios, UturnCompletes) {
  const auto s = fly("uturn");
  expect_every_check_passes(s);
  ASSERT_NE(find_check(s, "final-distance"), nullptr);
  EXPECT_LE(find_check(s, "final-distance")->value, 10.0);
}

// Wings level within 15 s of the failure, altitude loss under 60 m, aileron rate within its
// shrinking bound.
TEST(AircraftScenarios, AileronFailureRecoversLevelFlight) {
  const auto s = fly("aileron-failure");
  EXPECT_FALSE(s.diverged);
  ASSERT_TRUE(s.time_to_wings_level.has_value());
  EXPECT_LT(*s.time_to_wings_level, 15.0);
  ASSERT_TRUE(s.altitude_lost.has_value());
  EXPECT_LT(*s.altitude_lost, 60.0);
  ASSERT_NE(find_check(s, "rate-within-bound"), nullptr);
  EXPECT_TRUE(find_check(s, "rate-within-bound")->passed);
}

// Revealed at 3.0 s (2.5 s before ball 1's surface), both balls are avoided: ball 2 cleared
// (min |p - pO| / RO >= 1), ball 1 entered by at most 10 % of its radius.
TEST(AircraftScenarios, ObstaclesAvoidsBallTwoAndEntersBallOneByAtMostTenPercent) {
  const auto s = fly("obstacles");
  expect_every_check_passes(s);
  ASSERT_EQ(s.obstacle_min_ratio.size(), 2u);
  EXPECT_GE(s.obstacle_min_ratio[1], 1.0);
  EXPECT_GE(s.obstacle_min_ratio[0], 0.9);
  ASSERT_EQ(s.escapes.size(), 1u);  // reported: the plant could get 1.13 R away at best
  EXPECT_GT(s.escapes[0].best, 1.0);
}

// Revealed at the paper's 3.5 s, no control avoids ball 1 (the plant's best escape is about
// 0.66 R); the controller gets at least 85 % of the best escape's distance and clears ball 2.
TEST(AircraftScenarios, ObstaclesLateGetsWithinFifteenPercentOfThePlantsBestEscape) {
  const auto s = fly("obstacles-late");
  expect_every_check_passes(s);
  ASSERT_EQ(s.escapes.size(), 1u);
  EXPECT_LT(s.escapes[0].best, 0.9);
  EXPECT_NEAR(s.escapes[0].flown_by_plant, s.escapes[0].best, 2e-3);
  EXPECT_GE(s.escapes[0].ratio, 0.85);
  EXPECT_GE(s.obstacle_min_ratio[1], 1.0);
}

// Through inverted flight at above 15 m/s and back, upright and on the final straight, the
// envelope within the physical limits + 2 % and every status zero: the scenario file's checks,
// with its envelope slack weight (1e4: at the model's 100 the 5.6 g pull-up is paid in slack).
TEST(AircraftScenarios, FlipCompletesWithinTheEnvelope) {
  const auto s = fly("flip");
  expect_every_check_passes(s);
  ASSERT_NE(find_check(s, "envelope-within"), nullptr);
  EXPECT_LE(find_check(s, "envelope-within")->value, 1.02);
}

}  // namespace
